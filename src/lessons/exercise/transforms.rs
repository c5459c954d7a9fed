//! The Transforms exercise (notes §3): the image of a point under a product of two factors in
//! the plane, step by step (the right factor acts first), and which order of the two factors
//! takes the point to a given target (`T·Rz` versus `Rz·T`).
//!
//! Level 1 deals small integer translations, quarter-turn rotations and positive scales;
//! level 2 negative scales and, beside a translation, rotations by any multiple of 15°;
//! level 3 translations and points up to ±1000 and scales up to 10. The order question needs
//! the two products to move the point to different places, which dealing decides in integers:
//! by exact integer images for quarter turns, and for a translation `t ≠ 0` beside a rotation
//! by `θ ≢ 0 (mod 360°)` always (`R·T·P − T·R·P = R·t − t ≠ 0`).

use glam::{DVec3, DVec4};

use super::{Case, Expected, Level, Question, coin, pick};
use crate::lessons::explain::{Explanation, LineKind};
use crate::num;
use crate::random::SplitMix64;
use crate::space::expr::{Factor, product};

/// Answers are accepted to this distance in each coordinate.
const TOLERANCE: f64 = 0.01;

/// Deals tried for a pair whose two orders differ before the order question is left out.
const TRIES: u32 = 32;

/// A dealt factor, in integers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Dealt {
    /// `T(a, b)`.
    T(i64, i64),
    /// `Rz(θ)`, θ in degrees.
    R(i64),
    /// `S(a, b)`.
    S(i64, i64),
}

impl Dealt {
    /// The core's factor.
    fn factor(self) -> Factor {
        match self {
            Dealt::T(a, b) => Factor::Translate(DVec3::new(a as f64, b as f64, 0.0)),
            Dealt::R(deg) => Factor::RotateZ(deg as f64),
            Dealt::S(a, b) => Factor::Scale(DVec3::new(a as f64, b as f64, 1.0)),
        }
    }

    /// The image of `p` in exact integers, when it is one (every factor but a rotation off the
    /// quarter turns).
    fn exact_image(self, (x, y): (i64, i64)) -> Option<(i64, i64)> {
        match self {
            Dealt::T(a, b) => Some((x + a, y + b)),
            Dealt::S(a, b) => Some((a * x, b * y)),
            Dealt::R(deg) => match deg.rem_euclid(360) {
                0 => Some((x, y)),
                90 => Some((-y, x)),
                180 => Some((-x, -y)),
                270 => Some((y, -x)),
                _ => None,
            },
        }
    }
}

/// The three kinds of factor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    T,
    R,
    S,
}

/// Deals the point and the two factors, and asks for the image in two steps and the order.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let mut dealt = deal_pair(rng, level);
    let mut tries = 1;
    while !orders_differ(dealt) && tries < TRIES {
        dealt = deal_pair(rng, level);
        tries += 1;
    }
    let (p, a, b) = dealt;
    let point = DVec4::new(p.0 as f64, p.1 as f64, 0.0, 1.0);
    let (fa, fb) = (a.factor(), b.factor());
    let after_b = fb.matrix() * point;
    let after_ab = product(&[fa, fb]) * point;
    let after_ba = product(&[fb, fa]) * point;
    let (sa, sb) = (fa.symbol(), fb.symbol());
    let pair = |v: DVec4| format!("({}, {})", shown(v.x), shown(v.y));
    let p_text = format!("({}, {})", p.0, p.1);

    let mut first = Explanation::new(format!("{fb} acts first"));
    first.push(
        LineKind::Formula,
        format!("P′ = {sa}·{sb}·P = {sa}·({sb}·P): the rightmost factor acts on P first"),
    );
    first.push_secret(
        LineKind::Substituted,
        format!("{sb}·P = {fb}·{p_text} = {}", pair(after_b)),
    );
    let mut second = first.clone();
    second.title = format!("{fa} acts second");
    second.push_secret(
        LineKind::Substituted,
        format!(
            "{sa}·({sb}·P) = {fa}·{} = {}",
            pair(after_b),
            pair(after_ab)
        ),
    );
    let mut questions = vec![
        image_question(format!("{sb}·P, the point after {fb}"), after_b, first),
        image_question(
            format!("P′ = {sa}·{sb}·P, the point after both"),
            after_ab,
            second,
        ),
    ];
    if orders_differ(dealt) {
        let target_is_ab = coin(rng);
        let target = if target_is_ab { after_ab } else { after_ba };
        let mut order = Explanation::new("Order of the factors");
        order.push(
            LineKind::Formula,
            "Matrix products do not commute: in X·Y·P, Y acts first",
        );
        order.push_secret(
            LineKind::Substituted,
            format!("{sa}·{sb}·P = {}", pair(after_ab)),
        );
        order.push_secret(
            LineKind::Substituted,
            format!("{sb}·{sa}·P = {}", pair(after_ba)),
        );
        questions.push(Question {
            prompt: format!("Which product takes P = {p_text} to {}", pair(target)),
            expected: Expected::Choice {
                options: vec![format!("{sa}·{sb}"), format!("{sb}·{sa}")],
                right: usize::from(!target_is_ab),
            },
            explanation: order,
            next_pixel: None,
        });
    }
    Case {
        setup: vec![
            format!("In the plane: P = {p_text}, {sa} = {fa}, {sb} = {fb}."),
            "Rotations are counterclockwise in degrees; products read as the notes write \
             them, the rightmost factor acting first."
                .to_owned(),
        ],
        questions,
    }
}

/// A question asking for `v`'s coordinates.
fn image_question(what: String, v: DVec4, explanation: Explanation) -> Question {
    Question {
        prompt: what,
        expected: Expected::Numbers {
            names: vec!["x".to_owned(), "y".to_owned()],
            values: vec![v.x, v.y],
            tolerance: TOLERANCE,
        },
        explanation,
        next_pixel: None,
    }
}

/// A coordinate as the explanations print it: three places, as the answers are checked to
/// ±0.01.
fn shown(x: f64) -> String {
    num::fixed(x, 3)
}

/// The point and the two factors, `A` then `B`, of two different kinds.
fn deal_pair(rng: &mut SplitMix64, level: Level) -> ((i64, i64), Dealt, Dealt) {
    const PAIRS: [(Kind, Kind); 3] = [(Kind::T, Kind::R), (Kind::T, Kind::S), (Kind::R, Kind::S)];
    let (mut ka, mut kb) = PAIRS[rng.below(3) as usize];
    if coin(rng) {
        (ka, kb) = (kb, ka);
    }
    let with_translation = ka == Kind::T || kb == Kind::T;
    let reach = if level == Level::Large { 1000 } else { 5 };
    let p = (pick(rng, -reach, reach), pick(rng, -reach, reach));
    let mut factor = |kind| match kind {
        Kind::T => loop {
            let t = Dealt::T(pick(rng, -reach, reach), pick(rng, -reach, reach));
            if t != Dealt::T(0, 0) {
                break t;
            }
        },
        Kind::R if level == Level::Any && with_translation => Dealt::R(15 * pick(rng, 1, 23)),
        Kind::R => Dealt::R(90 * pick(rng, 1, 3)),
        Kind::S => {
            let (lo, hi) = match level {
                Level::First => (1, 3),
                Level::Any => (-3, 3),
                Level::Large => (1, 10),
            };
            let mut side = || loop {
                let s = pick(rng, lo, hi);
                if s != 0 {
                    break s;
                }
            };
            Dealt::S(side(), side())
        }
    };
    let (a, b) = (factor(ka), factor(kb));
    (p, a, b)
}

/// Whether `A·B·P ≠ B·A·P`, decided in integers.
fn orders_differ((p, a, b): ((i64, i64), Dealt, Dealt)) -> bool {
    let twice = |x: Dealt, y: Dealt| y.exact_image(p).and_then(|q| x.exact_image(q));
    match (twice(a, b), twice(b, a)) {
        (Some(ab), Some(ba)) => ab != ba,
        // A rotation off the quarter turns is dealt only beside a translation t ≠ 0.
        _ => true,
    }
}
