//! The explanations read headless: the substituted numbers are the algorithm's, quiz mode hides
//! what gives the answer away, and the shown numbers evaluate to the shown result.

use glam::{DVec3, IVec2};
use proptest::prelude::*;
use rasterlab::lessons::circles::{CircleSetup, compare_variants};
use rasterlab::lessons::explain::circle::circle_step;
use rasterlab::lessons::explain::lighting::{PointLighting, lighting_at_point};
use rasterlab::lessons::explain::line::line_step;
use rasterlab::lessons::explain::{Explanation, LineKind};
use rasterlab::raster::circle::{CircleTrace, CircleVariant, DecisionValue};
use rasterlab::raster::line::{LineTrace, TieRule};
use rasterlab::scene::{Material, Overflow, SpecularModel, Technique};
use rasterlab::shade::lighting::{EyeLight, Shader, Terms};

use crate::run::rasterlab;

/// The text of every line, quiz mode on or off.
fn shown(e: &Explanation, quiz: bool) -> String {
    e.shown(quiz).map(|l| format!("{}\n", l.text)).collect()
}

proptest! {
    #![proptest_config(crate::proptest_config())]
    #[test]
    fn line_explanations_carry_the_trace_s_numbers(
        from in prop::array::uniform2(-50i32..50),
        to in prop::array::uniform2(-50i32..50),
        tie in prop::sample::select(TieRule::ALL.to_vec()),
    ) {
        let trace = LineTrace::new(IVec2::from(from), IVec2::from(to), tie);
        for step in trace.steps() {
            let e = line_step(&trace, &step);
            let text = shown(&e, false);
            let Some(dec) = step.decision else {
                prop_assert!(text.contains("The loop has ended"));
                continue;
            };
            prop_assert!(text.contains(&format!("·{} = {}\n", trace.du, dec.d)), "{}", text);
            prop_assert!(text.contains(&format!(" = {} = 2dv = L", trace.l_increment())), "{}", text);
            prop_assert!(text.contains(&format!(" = {} = 2(dv − du) = H", trace.h_increment())), "{}", text);
            prop_assert!(text.contains(&format!(" = {}\n", dec.d_next)), "{}", text);
            // The quiz keeps the formulas and hides the verdicts and every line showing d.
            prop_assert!(e.of_kind(LineKind::Verdict).all(|l| l.quiz_hides));
            prop_assert!(e.of_kind(LineKind::Formula).all(|l| !l.quiz_hides));
            let quiz = shown(&e, true);
            prop_assert!(!quiz.contains(&format!("= {}\n", dec.d)), "{}", quiz);
        }
    }
}

/// The numbers of every `(x, y)` pair in `text`, in order.
fn pairs(text: &str) -> Vec<(f64, f64)> {
    text.split('(')
        .skip(1)
        .filter_map(|rest| {
            let (inside, _) = rest.split_once(')')?;
            let (x, y) = inside.split_once(", ")?;
            Some((x.trim().parse().ok()?, y.trim().parse().ok()?))
        })
        .collect()
}

/// The explanation's line starting with `prefix`.
fn line_starting<'a>(text: &'a str, prefix: &str) -> &'a str {
    text.lines()
        .map(str::trim)
        .find(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no line {prefix:?} in\n{text}"))
}

/// What step `k`'s explanation says, in x, y: the two candidates with their names, the midpoint,
/// and the offsets that take it to the next midpoint after each candidate.
struct SaidStep {
    names: [String; 2],
    candidates: [(f64, f64); 2],
    midpoint: (f64, f64),
    offsets: [(f64, f64); 2],
}

fn said(trace: &LineTrace, k: u64) -> Option<SaidStep> {
    let step = trace.step(k)?;
    step.decision?;
    let text = line_step(trace, &step).to_string();
    let candidates = line_starting(&text, "Candidates:");
    let words: Vec<&str> = candidates.split_whitespace().collect();
    let names = [words[1].to_owned(), words[6].to_owned()];
    let c = pairs(candidates);
    let m = pairs(line_starting(&text, "Midpoint between them:"));
    let next = line_starting(&text, "Next midpoint:");
    let o = pairs(next);
    assert!(
        next.contains(&format!("after {},", names[0]))
            && next.contains(&format!("after {};", names[1])),
        "{next}"
    );
    Some(SaidStep {
        names,
        candidates: [c[0], c[1]],
        midpoint: m[0],
        offsets: [o[0], o[1]],
    })
}

#[test]
fn every_line_case_explains_itself_in_the_octant_s_own_x_and_y() {
    let mut lines: Vec<(IVec2, IVec2)> = rasterlab::lessons::lines::presets()
        .into_iter()
        .map(|p| (p.case.from, p.case.to))
        .collect();
    // Every octant, both axes in both directions, the diagonals, and zero length.
    for x in [-8, -3, 0, 3, 8] {
        for y in [-8, -3, 0, 3, 8] {
            lines.push((IVec2::new(2, -1), IVec2::new(2 + x, y - 1)));
        }
    }
    for (from, to) in lines {
        for tie in TieRule::ALL {
            let trace = LineTrace::new(from, to, tie);
            let n = trace.decision_count();
            // The first and last steps of long lines; every step of short ones.
            let ks: Vec<u64> = (0..n.min(12)).chain(n.saturating_sub(12)..n).collect();
            for k in ks {
                let here = said(&trace, k).unwrap();
                let case = format!("{from} → {to}, {tie:?}, step {k}");
                let pixel = trace.step(k).unwrap().pixel.as_dvec2();
                let [a, b] = here.candidates;
                assert_ne!(a, b, "{case}: the two candidates are one pixel");
                assert_ne!(here.names[0], here.names[1], "{case}");
                // Each candidate is a neighbour of the plotted pixel, reached by its offset.
                for (c, o) in here.candidates.iter().zip(here.offsets) {
                    assert_eq!((c.0 - pixel.x, c.1 - pixel.y), o, "{case}: candidate {c:?}");
                }
                let between = ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
                assert_eq!(
                    here.midpoint, between,
                    "{case}: M is not between the candidates"
                );
                // The offset of the move taken takes M to the next step's midpoint.
                let choice = trace.step(k).unwrap().decision.unwrap().choice;
                let taken = here
                    .names
                    .iter()
                    .position(|n| n == trace.choice_name(choice));
                let o = here.offsets[taken.unwrap()];
                if let Some(next) = said(&trace, k + 1) {
                    let m = here.midpoint;
                    assert_eq!(
                        (m.0 + o.0, m.1 + o.1),
                        next.midpoint,
                        "{case}: M′ ≠ M + offset"
                    );
                }
            }
        }
    }
}

#[test]
fn the_verdict_states_the_notes_sign_rule() {
    let trace = LineTrace::new(IVec2::ZERO, IVec2::new(8, 3), TieRule::Diagonal);
    let text = |k| line_step(&trace, &trace.step(k).unwrap()).to_string();
    let first = text(0);
    assert!(
        first.contains("F(M) = -1 < 0: M is above the line (F < 0 above, > 0 below) → L = E"),
        "{first}"
    );
    assert!(
        text(1).contains("F(M) = 2 > 0: M is below the line"),
        "{}",
        text(1)
    );
    // The literal reading of the tie at k = 3 runs straight on to (8, 1).
    assert!(
        text(3).contains("runs straight on to (8, 1) instead of ending at (8, 3)"),
        "{}",
        text(3)
    );
}

#[test]
fn circle_explanations_show_f_of_m_exactly_and_derive_the_updates() {
    for radius in 1..=120 {
        let trace = CircleTrace::new(IVec2::new(3, -2), radius, CircleVariant::Integer).unwrap();
        for step in trace.steps() {
            let e = circle_step(&trace, &step);
            let text = shown(&e, false);
            let Some(dec) = step.decision else { continue };
            let DecisionValue::Int(d) = dec.d else {
                unreachable!("the integer variant")
            };
            // d = F(M) − ¼, so F(M) = d + ¼, printed exactly.
            let f = (d as f64) + 0.25;
            assert!(text.contains(&format!(" = {f}\n")), "R = {radius}: {text}");
            assert!(text.contains(&format!(" = {} = 2x_p + 3 = ΔE", dec.delta_e)));
            assert!(text.contains(&format!(" = {} = 2(x_p − y_p) + 5 = ΔSE", dec.delta_se)));
            assert!(!shown(&e, true).contains(&format!(" = {f}\n")));
            assert!(!shown(&e, true).contains('→'));
        }
    }
}

#[test]
fn the_variant_comparison_finds_the_same_pixels_and_can_be_cancelled() {
    let setup = CircleSetup {
        center: IVec2::ZERO,
        radius: 40,
        variant: CircleVariant::F32,
        show_duplicates: false,
    };
    let rows = compare_variants(&setup, &mut |_| true).unwrap();
    assert_eq!(rows.len(), CircleVariant::ALL.len());
    assert!(rows.iter().all(|r| r.verdict == "same pixels"), "{rows:?}");
    assert!(compare_variants(&setup, &mut |f| f < 0.5).is_none());
}

#[test]
fn a_long_octant_is_compared_in_many_short_steps() {
    // 707,107 octant steps per variant: several steps of the comparison each, in order.
    let setup = CircleSetup {
        center: IVec2::ZERO,
        radius: 1_000_000,
        variant: CircleVariant::Integer,
        show_duplicates: false,
    };
    let (mut steps, mut last) = (0, 0.0);
    let rows = compare_variants(&setup, &mut |f| {
        assert!(f >= last, "the fraction went from {last} back to {f}");
        (steps, last) = (steps + 1, f);
        true
    })
    .unwrap();
    assert!(rows.iter().all(|r| r.verdict == "same pixels"), "{rows:?}");
    // A trace per variant, then 4 steps of comparison each; the last step is not reported.
    let variants = CircleVariant::ALL.len();
    assert!(steps + 1 >= variants + 4 * variants, "{steps} steps");
}

/// Evaluates an arithmetic expression as the explanations print it (`+ − · / ^ ²`, brackets,
/// `max(a, b)`, `min(a, b)`); `None` for anything else, such as a symbol.
fn evaluate(text: &str) -> Option<f64> {
    let chars: Vec<char> = text.chars().filter(|c| !c.is_whitespace()).collect();
    let mut p = Parser { chars, at: 0 };
    let v = p.expr()?;
    (p.at == p.chars.len()).then_some(v)
}

struct Parser {
    chars: Vec<char>,
    at: usize,
}

impl Parser {
    fn peek(&self) -> Option<char> {
        self.chars.get(self.at).copied()
    }

    fn eat(&mut self, c: char) -> bool {
        let hit = self.peek() == Some(c);
        self.at += usize::from(hit);
        hit
    }

    fn expr(&mut self) -> Option<f64> {
        let mut v = self.term()?;
        loop {
            if self.eat('+') {
                v += self.term()?;
            } else if self.eat('−') {
                v -= self.term()?;
            } else {
                return Some(v);
            }
        }
    }

    fn term(&mut self) -> Option<f64> {
        let mut v = self.power()?;
        loop {
            if self.eat('·') {
                v *= self.power()?;
            } else if self.eat('/') {
                v /= self.power()?;
            } else {
                return Some(v);
            }
        }
    }

    fn power(&mut self) -> Option<f64> {
        let mut v = self.atom()?;
        loop {
            if self.eat('^') {
                v = v.powf(self.atom()?);
            } else if self.eat('²') {
                v *= v;
            } else {
                return Some(v);
            }
        }
    }

    fn atom(&mut self) -> Option<f64> {
        if self.eat('(') {
            let v = self.expr()?;
            return self.eat(')').then_some(v);
        }
        if self.eat('[') {
            let v = self.expr()?;
            return self.eat(']').then_some(v);
        }
        for (name, f) in [
            ("max(", f64::max as fn(f64, f64) -> f64),
            ("min(", f64::min),
        ] {
            let word: Vec<char> = name.chars().collect();
            if self.chars[self.at..].starts_with(&word) {
                self.at += word.len();
                let a = self.expr()?;
                self.eat(',').then_some(())?;
                let b = self.expr()?;
                return self.eat(')').then_some(f(a, b));
            }
        }
        let start = self.at;
        self.eat('-');
        while self.peek().is_some_and(|c| c.is_ascii_digit() || c == '.') {
            self.at += 1;
        }
        let number: String = self.chars[start..self.at].iter().collect();
        number.parse().ok()
    }
}

/// Checks every substituted line of a lighting explanation: each `= expression =` part that
/// is arithmetic evaluates to the shown result, within 0.6 of its last digit (half a digit for
/// its rounding, a tenth for the inputs' six decimals).
fn check_substitutions(e: &Explanation) -> Result<(), String> {
    for line in e.of_kind(LineKind::Substituted) {
        for text in line.text.lines() {
            if text.contains("is not a number") {
                continue;
            }
            let parts: Vec<&str> = text.split(" = ").collect();
            let shown = parts.last().expect("split yields a part");
            let result: f64 = shown.parse().map_err(|_| format!("no result: {text}"))?;
            let decimals = shown.split_once('.').map_or(0, |(_, f)| f.len());
            let unit = 10f64.powi(-(decimals as i32));
            let mut checked = 0;
            for part in &parts[1..parts.len() - 1] {
                if let Some(v) = evaluate(part) {
                    checked += 1;
                    if (v - result).abs() > 0.6 * unit {
                        return Err(format!("{part} = {v}, shown {shown}: {text}"));
                    }
                }
            }
            if checked == 0 {
                return Err(format!("nothing to evaluate: {text}"));
            }
        }
    }
    Ok(())
}

fn light(position: DVec3, diffuse: f64) -> EyeLight {
    EyeLight {
        index: 0,
        positional: true,
        position,
        ambient: DVec3::splat(0.1),
        diffuse: DVec3::new(diffuse, 0.9, 0.7),
        specular: DVec3::ONE,
        k: [0.5, 0.05, 0.01],
        spot_direction: DVec3::NEG_Z,
        spot_exponent: 0.0,
        spot_cutoff_deg: 180.0,
    }
}

#[allow(clippy::too_many_arguments)]
fn explain(
    technique: Technique,
    model: SpecularModel,
    clamp: bool,
    material: &Material,
    lights: &[EyeLight],
    p: DVec3,
    n: DVec3,
) -> Explanation {
    let m_a = DVec3::new(0.3, 0.25, 0.2);
    let terms = vec![Terms::ALL; lights.len()];
    let enabled = vec![true; lights.len()];
    let shader = Shader::new(
        technique, material, m_a, lights, &terms, &enabled, model, false,
    )
    .with_attenuation_clamp(clamp, technique);
    let breakdown = shader.breakdown(p, n, Overflow::Clamp);
    lighting_at_point(&PointLighting {
        technique,
        specular_model: shader.specular_model,
        clamp_attenuation: clamp,
        material,
        global_ambient: m_a,
        lights,
        breakdown: &breakdown,
        interpolated: false,
    })
}

fn material(shininess: f64) -> Material {
    Material {
        emission: [0.05, 0.0, 0.0, 1.0],
        ambient: [0.6, 0.3, 0.1, 1.0],
        diffuse: [0.6, 0.3, 0.1, 1.0],
        specular: [0.9, 0.8, 0.5, 1.0],
        shininess,
        k_i: 0.8,
        k_a: 0.3,
        k_d: 0.9,
        k_s: 0.6,
    }
}

#[test]
fn rounded_n_dot_h_under_the_power_40_reproduces_the_result() {
    // A highlight near its peak: N·H ≈ 0.99, where three decimals moved (N·H)^40 by 0.02.
    let n = DVec3::new(0.05, 0.1, 1.0).normalize();
    let lights = [light(DVec3::new(0.3, 0.4, 2.0), 1.0)];
    for model in [SpecularModel::BlinnPhong, SpecularModel::Phong] {
        let e = explain(
            Technique::OpenGl,
            model,
            false,
            &material(40.0),
            &lights,
            DVec3::new(0.0, 0.0, -1.0),
            n,
        );
        check_substitutions(&e).unwrap();
        assert!(e.to_string().contains("^40"), "{e}");
    }
}

proptest! {
    #![proptest_config(crate::proptest_config())]
    #[test]
    fn shown_numbers_evaluate_to_the_shown_result(
        technique in prop::sample::select(Technique::ALL.to_vec()),
        blinn: bool,
        clamp: bool,
        shininess in prop_oneof![Just(40.0), Just(128.0), 0.0f64..200.0],
        lights in prop::collection::vec((prop::array::uniform3(-5.0f64..5.0), 0.0f64..1.0), 1..4),
        p in prop::array::uniform3(-1.0f64..1.0),
        n in prop::array::uniform3(-1.0f64..1.0),
    ) {
        let lights: Vec<EyeLight> = lights
            .iter()
            .enumerate()
            .map(|(i, (position, diffuse))| EyeLight { index: i, ..light(DVec3::from(*position), *diffuse) })
            .collect();
        let model = if blinn { SpecularModel::BlinnPhong } else { SpecularModel::Phong };
        let p = DVec3::from(p) - DVec3::new(0.0, 0.0, 3.0);
        let n = DVec3::from(n).normalize_or(DVec3::Z);
        let e = explain(technique, model, clamp, &material(shininess), &lights, p, n);
        prop_assert!(check_substitutions(&e).is_ok(), "{:?}\n{}", check_substitutions(&e), e);
    }
}

#[test]
fn techniques_6_and_7_show_and_use_the_notes_r_dot_v_by_default() {
    let lights = [light(DVec3::new(1.0, 1.0, 1.0), 1.0)];
    let (p, n) = (
        DVec3::new(0.0, 0.0, -3.0),
        DVec3::new(0.2, 0.1, 1.0).normalize(),
    );
    for (technique, dot) in [
        (Technique::T6, "R·V"),
        (Technique::T7, "R·V"),
        (Technique::OpenGl, "N·H"),
    ] {
        let as_written = explain(
            technique,
            SpecularModel::ByTechnique,
            false,
            &material(30.0),
            &lights,
            p,
            n,
        );
        let formula = &as_written.of_kind(LineKind::Formula).next().unwrap().text;
        assert!(formula.contains(dot), "{technique:?}: {formula}");
        let explicit = if dot == "R·V" {
            SpecularModel::Phong
        } else {
            SpecularModel::BlinnPhong
        };
        let same = explain(technique, explicit, false, &material(30.0), &lights, p, n);
        assert_eq!(as_written.to_string(), same.to_string());
    }
}

#[test]
fn cli_trace_explain_prints_the_lesson_s_lines() {
    let out = rasterlab(&["trace", "line", "0", "0", "8", "3", "--explain"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let trace = LineTrace::new(IVec2::ZERO, IVec2::new(8, 3), TieRule::default());
    let expected: String = trace
        .steps()
        .map(|s| line_step(&trace, &s).to_string())
        .collect();
    assert_eq!(text, expected);
    let out = rasterlab(&["trace", "circle", "10", "--explain"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("F(M) = (x_p + 1)² + (y_p − ½)² − R²"),
        "{text}"
    );
    assert!(text.contains("= 1² + 9.5² − 10² = -8.75"), "{text}");
}

#[test]
fn cli_light_explain_substitutes_each_vertex() {
    let dir = std::env::temp_dir().join("rasterlab-explain-light");
    std::fs::create_dir_all(&dir).unwrap();
    let case = dir.join("case.json");
    std::fs::write(
        &case,
        r#"{"material":{"specular":[1,1,1,1],"shininess":40},
            "lights":[{"position":[1,1,2,0]}],
            "vertices":[{"position":[0,0,-1],"normal":[0.1,0.2,1]},{"position":[0,0,-1]}]}"#,
    )
    .unwrap();
    let out = rasterlab(&["light", case.to_str().unwrap(), "--explain"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("vertex 0: OpenGL at the point\n"),
        "{text}"
    );
    assert!(text.contains("vertex 1: OpenGL at the point\n"), "{text}");
    assert_eq!(text.matches("  V_r = ").count(), 2, "{text}");
}

#[test]
fn illumination_and_shading_state_saved_before_the_move_still_loads() {
    // The fields of the app's former IlluminationSaved and ShadingSaved, as eframe saved them.
    let old = "(scene: (version: 1, technique: T7), compare_specular: true, show_overflow: true)";
    let lesson: rasterlab::lessons::illumination::IlluminationLesson = ron::from_str(old).unwrap();
    assert!(lesson.compare_specular && lesson.show_overflow);
    assert_eq!(lesson.scene.technique, Technique::T7);
    let old = "(scanline: 0.25, show_normals: true, trace_normals: true)";
    let lesson: rasterlab::lessons::shading::ShadingLesson = ron::from_str(old).unwrap();
    assert!(lesson.show_normals && lesson.trace_normals && lesson.scanline == 0.25);
    assert!(!lesson.trace().is_empty());
}
