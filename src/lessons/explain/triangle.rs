//! The explanation of one step of a triangle's scan conversion (notes §5.5): Gouraud shading
//! interpolates the vertex values along the two edges a scanline crosses, then along the span
//! between the crossings, pixel by pixel (Phong shading does the same with normals).
//!
//! The numbers are the trace's own: the edge parameter from the vertices snapped to the fill
//! rule's 1/256-pixel grid, the span parameter from the two crossings of the scanline.

use glam::DVec3;

use super::lighting::num;
use super::{ExplainStep, Explanation, LineKind};
use crate::raster::triangle::{TraceValues, TriangleStep, TriangleStepKind, TriangleTrace};

/// The explanation of `step` of `trace`, in `I` for intensities (Gouraud shading) or
/// `N` for normals (Phong shading). `None` for a pixel step whose scanline has no crossings,
/// which a trace does not produce.
pub fn triangle_step(trace: &TriangleTrace, step: &TriangleStep) -> Option<Explanation> {
    let k = step.k;
    let normals = trace.values_kind() == TraceValues::Normals;
    let symbol = if normals { "N" } else { "I" };
    let mut e = Explanation::new(format!("Step {} of {}", k + 1, trace.len()));
    let y = step.pixel.y;
    match step.kind {
        TriangleStepKind::Edge { from, to, x } => {
            let [a, b] = [from, to].map(|i| trace.snapped_vertices()[i]);
            let [va, vb] = [from, to].map(|i| trace.values()[i]);
            let yc = f64::from(y) + 0.5;
            let t = (yc - a.y) / (b.y - a.y);
            e.push(
                LineKind::Note,
                format!(
                    "Scanline y = {y}: the edge from vertex {from} to vertex {to} crosses its \
                     centre line y + ½ = {}",
                    num(yc)
                ),
            );
            e.push(
                LineKind::Formula,
                format!(
                    "t = (y + ½ − y_{from})/(y_{to} − y_{from}),  x = x_{from} + t·(x_{to} − x_{from}),  \
                     {symbol} = {symbol}_{from} + t·({symbol}_{to} − {symbol}_{from})"
                ),
            );
            e.push(
                LineKind::Substituted,
                format!(
                    "t = ({} − {})/({} − {}) = {}",
                    num(yc),
                    num(a.y),
                    num(b.y),
                    num(a.y),
                    num(t)
                ),
            );
            e.push(
                LineKind::Substituted,
                format!(
                    "x = {} + {}·({} − {}) = {}",
                    num(a.x),
                    num(t),
                    num(b.x),
                    num(a.x),
                    num(x)
                ),
            );
            e.push(
                LineKind::Substituted,
                interpolation(symbol, va, vb, t, step.value, normals),
            );
        }
        TriangleStepKind::Span { first, last } if first <= last => {
            e.push(
                LineKind::Note,
                format!(
                    "Scanline y = {y}: the span covers pixels x = {first} to {last}, whose \
                     centres lie between the two crossings (the fill rule decides centres on an \
                     edge)"
                ),
            );
        }
        TriangleStepKind::Span { .. } => {
            e.push(
                LineKind::Note,
                format!("Scanline y = {y}: no pixel centre lies between the crossings"),
            );
        }
        TriangleStepKind::Pixel => {
            let (left, right) = crossings(trace, k)?;
            let (x_l, x_r) = (edge_x(left), edge_x(right));
            let xc = f64::from(step.pixel.x) + 0.5;
            let t = if x_r > x_l {
                (xc - x_l) / (x_r - x_l)
            } else {
                0.0
            };
            e.push(
                LineKind::Note,
                format!(
                    "Pixel ({}, {y}), between the crossings x_L = {} and x_R = {}",
                    step.pixel.x,
                    num(x_l),
                    num(x_r)
                ),
            );
            e.push(
                LineKind::Formula,
                format!(
                    "t = (x + ½ − x_L)/(x_R − x_L),  {symbol} = {symbol}_L + t·({symbol}_R − {symbol}_L)"
                ),
            );
            e.push(
                LineKind::Substituted,
                format!(
                    "t = ({} − {})/({} − {}) = {}",
                    num(xc),
                    num(x_l),
                    num(x_r),
                    num(x_l),
                    num(t)
                ),
            );
            e.push(
                LineKind::Substituted,
                interpolation(symbol, left.value, right.value, t, step.value, normals),
            );
        }
    }
    if normals {
        e.push(
            LineKind::Note,
            "The interpolated normal is shorter than 1 between the vertices: it is normalized \
             before the lighting model runs at the pixel.",
        );
    }
    Some(e)
}

impl ExplainStep for TriangleTrace {
    fn explain_step(&self, step: &TriangleStep) -> Option<Explanation> {
        triangle_step(self, step)
    }
}

/// `v = a + t·(b − a)` with the numbers, per component for normals.
fn interpolation(symbol: &str, a: DVec3, b: DVec3, t: f64, v: DVec3, normals: bool) -> String {
    let one = |i: usize| {
        format!(
            "{} + {}·({} − {}) = {}",
            num(a[i]),
            num(t),
            num(b[i]),
            num(a[i]),
            num(v[i])
        )
    };
    if normals {
        ["x", "y", "z"]
            .iter()
            .enumerate()
            .map(|(i, c)| format!("{symbol}_{c} = {}", one(i)))
            .collect::<Vec<_>>()
            .join("\n")
    } else {
        format!("{symbol} = {}", one(0))
    }
}

/// The two edge crossings of the scanline of pixel step `k`: the Edge steps before its Span.
fn crossings(trace: &TriangleTrace, k: u64) -> Option<(&TriangleStep, &TriangleStep)> {
    let steps = &trace.steps()[..=usize::try_from(k).ok()?];
    let span = steps
        .iter()
        .rposition(|s| matches!(s.kind, TriangleStepKind::Span { .. }))?;
    Some((steps.get(span.checked_sub(2)?)?, steps.get(span - 1)?))
}

fn edge_x(step: &TriangleStep) -> f64 {
    match step.kind {
        TriangleStepKind::Edge { x, .. } => x,
        _ => f64::from(step.pixel.x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    #[test]
    fn every_step_is_explained_with_the_trace_s_value() {
        let trace = TriangleTrace::new(
            [
                DVec2::new(2.4, 1.3),
                DVec2::new(17.7, 5.6),
                DVec2::new(6.2, 12.8),
            ],
            [DVec3::splat(0.9), DVec3::splat(0.35), DVec3::splat(0.1)],
            TraceValues::Intensities,
            20,
            14,
        );
        assert!(!trace.is_empty());
        for (k, step) in trace.steps().iter().enumerate() {
            let e = trace.explain(k as u64).unwrap_or_default();
            let text = e.to_string();
            if !matches!(step.kind, TriangleStepKind::Span { .. }) {
                // The interpolation ends in the trace's value, and its parts give it back.
                let line = e
                    .of_kind(LineKind::Substituted)
                    .last()
                    .map(|l| l.text.clone());
                let line = line.unwrap_or_default();
                assert!(
                    line.ends_with(&format!("= {}", num(step.value.x))),
                    "{text}"
                );
            }
        }
        assert!(trace.explain(trace.len()).is_none());
    }
}
