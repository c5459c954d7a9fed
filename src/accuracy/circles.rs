//! What circle rasterization costs and what it gets wrong (notes §2): the naive forms the notes
//! set out to avoid, against the midpoint algorithm in its four arithmetics.
//!
//! - `sqrt per column`: for every column `x = −R … R`, the two pixels `(x, ±round(√(R² − x²)))`.
//!   One pixel per column, so the steep parts near `x = ±R` have gaps; the two rows meet twice
//!   on the x axis (duplicates).
//! - `parametric N`: `(round(R cos θ), round(R sin θ))` at `N` equal steps of θ. Too few steps
//!   for the circumference (`2πR` pixels) leave gaps; too many plot pixels again and again.
//!   `parametric 8R` takes `N = 8R`, a step of `2π/8 ≈ 0.79` pixels, always enough.
//! - `integer`, `float` (the notes' Figure 3), `second-order`, `f32`: the midpoint algorithm,
//!   [`crate::raster::circle::draw_circle`] in each [`CircleVariant`]'s own arithmetic and
//!   named by its `cli_name`. All four light the same pixels at these radii (`f32` first differs
//!   at R = 8,391,511); what differs is the time.
//!
//! **Errors.** `max_radial_error`: the largest `|√(x² + y²) − R|` over the lit pixels (≤ ½ + a
//! little for the midpoint circle, which picks the nearest pixel per column of each octant).
//! `gaps`: the lit pixels, sorted by angle around the centre, form a closed walk; every step of
//! it to a pixel that is not one of the 8 neighbours is a gap. `duplicates`: pixels plotted more
//! than once, counted once per extra plot. Both are summed over the radii.
//!
//! **Input.** Every radius 1–128 (quick) or 1–512, centred at the origin. One item is one pixel
//! of the midpoint circle, the same count for every variant.

use std::f64::consts::TAU;

use glam::IVec2;

use super::{Offer, Variant};
use crate::raster::circle::{CircleTrace, CircleVariant, draw_circle};
use crate::work::once;

/// A way to draw a circle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CircleMethod {
    /// Two pixels per column from `√(R² − x²)`.
    SqrtPerColumn,
    /// `N` samples of `(R cos θ, R sin θ)`.
    Parametric(u32),
    /// `N = 8R` samples of `(R cos θ, R sin θ)`.
    ParametricEightR,
    /// The midpoint algorithm in one arithmetic.
    Midpoint(CircleVariant),
}

impl CircleMethod {
    /// Every method measured, in the order the table lists them.
    pub const ALL: [CircleMethod; 8] = [
        CircleMethod::SqrtPerColumn,
        CircleMethod::Parametric(64),
        CircleMethod::Parametric(512),
        CircleMethod::ParametricEightR,
        CircleMethod::Midpoint(CircleVariant::Integer),
        CircleMethod::Midpoint(CircleVariant::Float),
        CircleMethod::Midpoint(CircleVariant::SecondOrder),
        CircleMethod::Midpoint(CircleVariant::F32),
    ];

    /// The name in [`Row::variant`]: the midpoint variants' `cli_name`, `sqrt per column`,
    /// `parametric 64`, `parametric 8R`, …
    pub fn name(self) -> String {
        match self {
            CircleMethod::SqrtPerColumn => "sqrt per column".to_owned(),
            CircleMethod::Parametric(n) => format!("parametric {n}"),
            CircleMethod::ParametricEightR => "parametric 8R".to_owned(),
            CircleMethod::Midpoint(v) => v.cli_name().to_owned(),
        }
    }

    /// Plots the circle of radius `trace.radius` around the origin into `sink`; `trace` is the
    /// midpoint trace of the right variant (built outside any timing: the `f32` one runs its
    /// loop once to build).
    fn plot(self, trace: &CircleTrace, sink: &mut impl FnMut(IVec2)) {
        let r = trace.radius;
        match self {
            CircleMethod::SqrtPerColumn => {
                let r2 = (r * r) as f64;
                for x in -r..=r {
                    // |y| ≤ R ≤ 512 here, so the casts are exact.
                    let y = (r2 - (x * x) as f64).sqrt().round() as i32;
                    sink(IVec2::new(x as i32, y));
                    sink(IVec2::new(x as i32, -y));
                }
            }
            CircleMethod::Parametric(n) => parametric(r, n, sink),
            CircleMethod::ParametricEightR => parametric(r, (8 * r).max(1) as u32, sink),
            CircleMethod::Midpoint(_) => draw_circle(trace, sink),
        }
    }

    /// The midpoint variant whose trace [`CircleMethod::plot`] wants.
    fn trace_variant(self) -> CircleVariant {
        match self {
            CircleMethod::Midpoint(v) => v,
            _ => CircleVariant::Integer,
        }
    }
}

fn parametric(r: i64, n: u32, sink: &mut impl FnMut(IVec2)) {
    let r = r as f64;
    let step = TAU / f64::from(n);
    for i in 0..n {
        let (s, c) = (step * f64::from(i)).sin_cos();
        sink(IVec2::new((r * c).round() as i32, (r * s).round() as i32));
    }
}

/// The error of one circle's plotted pixels (in plotting order, repeats included).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CircleError {
    /// The largest `|√(x² + y²) − R|` of a lit pixel, pixels.
    pub max_radial_error: f64,
    /// Steps between angularly consecutive lit pixels that are not 8-neighbours.
    pub gaps: u64,
    /// Plots beyond the first of the same pixel.
    pub duplicates: u64,
}

impl CircleError {
    /// Measures `plotted` as the circle of radius `r` around the origin.
    pub fn of(r: i64, plotted: &[IVec2]) -> CircleError {
        let mut distinct: Vec<IVec2> = plotted.to_vec();
        distinct.sort_unstable_by_key(|p| (p.x, p.y));
        distinct.dedup();
        let max_radial_error = distinct
            .iter()
            .map(|p| (p.as_dvec2().length() - r as f64).abs())
            .fold(0.0, f64::max);
        // Each angle once, not once per comparison: the sort is most of a prepare step.
        let mut by_angle: Vec<(f64, IVec2)> = distinct
            .iter()
            .map(|p| (f64::from(p.y).atan2(f64::from(p.x)), *p))
            .collect();
        by_angle.sort_by(|a, b| a.0.total_cmp(&b.0));
        let distinct: Vec<IVec2> = by_angle.into_iter().map(|(_, p)| p).collect();
        let n = distinct.len();
        let gaps = if n < 2 {
            0
        } else {
            (0..n)
                .filter(|&i| {
                    let step = distinct[(i + 1) % n] - distinct[i];
                    step.x.abs().max(step.y.abs()) > 1
                })
                .count() as u64
        };
        CircleError {
            max_radial_error,
            gaps,
            duplicates: (plotted.len() - n) as u64,
        }
    }

    fn add(&mut self, other: &CircleError) {
        self.max_radial_error = self.max_radial_error.max(other.max_radial_error);
        self.gaps += other.gaps;
        self.duplicates += other.duplicates;
    }
}

/// The pixels `method` plots for the circle of radius `r` (1–2²⁴) around the origin, in
/// plotting order, repeats included; `None` for a radius out of range.
pub fn plotted(method: CircleMethod, r: i64) -> Option<Vec<IVec2>> {
    let trace = CircleTrace::new(IVec2::ZERO, r, method.trace_variant()).ok()?;
    let mut out = Vec::new();
    method.plot(&trace, &mut |p| out.push(p));
    Some(out)
}

pub(super) fn offers(quick: bool) -> Vec<Offer> {
    CircleMethod::ALL
        .into_iter()
        .map(|method| Offer::new(method.name(), once(move || Some(prepare(method, quick)))))
        .collect()
}

/// `method` on every radius up to 128 (quick) or 512, with its error measured.
fn prepare(method: CircleMethod, quick: bool) -> Variant {
    let max_r = if quick { 128 } else { 512 };
    let traces: Vec<CircleTrace> = (1..=max_r)
        .filter_map(|r| CircleTrace::new(IVec2::ZERO, r, method.trace_variant()).ok())
        .collect();
    let items: u64 = traces.iter().map(CircleTrace::pixel_count).sum();
    let mut total = CircleError::default();
    let mut buffer = Vec::new();
    for trace in &traces {
        buffer.clear();
        method.plot(trace, &mut |p| buffer.push(p));
        total.add(&CircleError::of(trace.radius, &buffer));
    }
    let error = vec![
        ("max_radial_error", total.max_radial_error),
        ("gaps", total.gaps as f64),
        ("duplicates", total.duplicates as f64),
    ];
    Variant::new(method.name(), items, error, move || {
        let mut sum = 0u32;
        for trace in &traces {
            method.plot(trace, &mut |p| sum = sum.wrapping_add((p.x ^ p.y) as u32));
        }
        sum
    })
}
