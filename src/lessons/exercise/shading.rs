//! The Shading exercise (notes §5.5): the stepped triangle of Gouraud shading, which
//! interpolates the vertex intensities `I` along the two edges each scanline crosses and then
//! along the span between the crossings; from level 2, Phong shading's normals `N`,
//! interpolated the same way and not yet normalized. Asked: the value where a scanline
//! crosses an edge, and at two pixels of that scanline's span.
//!
//! Vertices are dealt as integer pixel positions (pixel corners; samples are at centres),
//! intensities and normal components in tenths. Which pixels a triangle covers is decided by
//! the trace's exact integer edge functions, so a triangle is dealt again, a bounded number of
//! times, until a scanline has two pixels to ask about. Level 1 is a 12 × 12 grid with
//! intensities; level 2 normals; level 3 a 1000 × 1000 grid.

use glam::{DVec2, DVec3};

use super::{Case, Expected, Level, Question, pick};
use crate::lessons::explain::triangle::triangle_step;
use crate::random::SplitMix64;
use crate::raster::triangle::{TraceValues, TriangleStep, TriangleStepKind, TriangleTrace};

/// Values are accepted to this distance.
const TOLERANCE: f64 = 0.01;

/// Triangles dealt before settling for one with fewer questions.
const TRIES: u32 = 32;

/// Deals a triangle and asks about one scanline of its trace.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let size = if level == Level::Large { 1000 } else { 12 };
    let kind = if level == Level::First {
        TraceValues::Intensities
    } else {
        TraceValues::Normals
    };
    let mut dealt = deal_trace(rng, size, kind);
    for _ in 1..TRIES {
        if row_with_pixels(&dealt.1).is_some() {
            break;
        }
        dealt = deal_trace(rng, size, kind);
    }
    let (vertices, trace) = dealt;
    let (symbol, shading) = match kind {
        TraceValues::Intensities => ("I", "Gouraud shading"),
        TraceValues::Normals => ("N", "Phong shading"),
    };
    let mut questions = Vec::new();
    if let Some((edge, pixels)) = row_with_pixels(&trace) {
        let y = edge.pixel.y;
        if let TriangleStepKind::Edge { from, to, .. } = edge.kind {
            questions.push(question(
                &trace,
                edge,
                format!(
                    "Scanline y = {y}, the edge from vertex {from} to vertex {to}: {symbol} \
                     where it crosses y + ½"
                ),
                kind,
            ));
        }
        let pick_pixel = |rng: &mut SplitMix64| pixels[rng.below(pixels.len() as u32) as usize];
        let (a, b) = (pick_pixel(rng), pick_pixel(rng));
        let mut asked = if a.k <= b.k { vec![a, b] } else { vec![b, a] };
        asked.dedup_by_key(|s| s.k);
        for step in asked {
            let p = step.pixel;
            questions.push(question(
                &trace,
                step,
                format!(
                    "Pixel ({}, {}) of the span: {symbol} at its centre",
                    p.x, p.y
                ),
                kind,
            ));
        }
    }
    let values = trace.values();
    let listed: Vec<String> = (0..3)
        .map(|i| {
            let v = values[i];
            let value = match kind {
                TraceValues::Intensities => crate::num::exact(v.x),
                TraceValues::Normals => format!(
                    "({}, {}, {})",
                    crate::num::exact(v.x),
                    crate::num::exact(v.y),
                    crate::num::exact(v.z)
                ),
            };
            format!(
                "vertex {i} at ({}, {}) with {symbol} = {value}",
                vertices[i].0, vertices[i].1
            )
        })
        .collect();
    Case {
        setup: vec![
            format!(
                "{shading} of a triangle on a {size} × {size} grid (y down, pixel centres at \
                 + ½): {}.",
                listed.join("; ")
            ),
            format!(
                "Along a scanline, {symbol} is interpolated along each crossed edge, then along \
                 the span between the crossings."
            ),
        ],
        questions,
    }
}

/// A question asking for `step`'s value.
fn question(
    trace: &TriangleTrace,
    step: &TriangleStep,
    prompt: String,
    kind: TraceValues,
) -> Question {
    let v = step.value;
    let expected = match kind {
        TraceValues::Intensities => Expected::Number {
            value: v.x,
            tolerance: TOLERANCE,
        },
        TraceValues::Normals => Expected::Numbers {
            names: ["N_x", "N_y", "N_z"].map(str::to_owned).to_vec(),
            values: v.to_array().to_vec(),
            tolerance: TOLERANCE,
        },
    };
    Question {
        prompt,
        expected,
        // Every step of a trace has an explanation (a span is never without crossings).
        explanation: triangle_step(trace, step).unwrap_or_default(),
        next_pixel: None,
    }
}

/// A triangle of non-zero area with integer vertices on the grid, and its trace.
fn deal_trace(
    rng: &mut SplitMix64,
    size: i64,
    kind: TraceValues,
) -> ([(i64, i64); 3], TriangleTrace) {
    loop {
        let vertices = [0; 3].map(|_| (pick(rng, 0, size), pick(rng, 0, size)));
        let [a, b, c] = vertices;
        let area = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
        if area == 0 {
            continue;
        }
        let mut tenths = |lo: i64, hi: i64| pick(rng, lo, hi) as f64 / 10.0;
        let values = [0; 3].map(|_| match kind {
            TraceValues::Intensities => DVec3::splat(tenths(0, 10)),
            TraceValues::Normals => DVec3::new(tenths(-10, 10), tenths(-10, 10), tenths(1, 10)),
        });
        let positions = vertices.map(|(x, y)| DVec2::new(x as f64, y as f64));
        let trace = TriangleTrace::new(positions, values, kind, size as u32, size as u32);
        return (vertices, trace);
    }
}

/// The first scanline with at least one pixel: its left edge step and its pixel steps.
fn row_with_pixels(trace: &TriangleTrace) -> Option<(&TriangleStep, Vec<&TriangleStep>)> {
    let steps = trace.steps();
    steps.iter().enumerate().find_map(|(i, edge)| {
        if !matches!(edge.kind, TriangleStepKind::Edge { .. }) || i + 2 >= steps.len() {
            return None;
        }
        // Two edge steps, the span, then the pixels of the row.
        let pixels: Vec<&TriangleStep> = steps[i + 3..]
            .iter()
            .take_while(|s| s.kind == TriangleStepKind::Pixel)
            .collect();
        (matches!(steps[i + 1].kind, TriangleStepKind::Edge { .. }) && pixels.len() >= 2)
            .then_some((edge, pixels))
    })
}
