//! The midpoint circle: every variant's stepped iterator against the integer fast path, on all
//! radii 1..=512. Throughput is in pixels (first-octant steps), so criterion's time per element
//! is the cost in ns per pixel.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::IVec2;
use rasterlab::raster::circle::{CircleTrace, CircleVariant, draw_circle};
use std::hint::black_box;

fn traces(variant: CircleVariant) -> Vec<CircleTrace> {
    (1..=512)
        .map(|r| CircleTrace::clamped(IVec2::ZERO, r, variant))
        .collect()
}

fn bench_circles(c: &mut Criterion) {
    let steps: u64 = traces(CircleVariant::Integer)
        .iter()
        .map(|t| t.decision_count() + 1)
        .sum();
    let mut group = c.benchmark_group("midpoint circle, radii 1..=512, per first-octant pixel");
    group.throughput(Throughput::Elements(steps));
    for variant in CircleVariant::ALL {
        let traces = traces(variant);
        group.bench_function(format!("steps ({})", variant.cli_name()), |b| {
            b.iter(|| {
                let mut sum = 0i64;
                for trace in &traces {
                    for step in trace.steps() {
                        sum += i64::from(step.offset.x ^ step.offset.y);
                    }
                }
                black_box(sum)
            })
        });
    }
    let traces = traces(CircleVariant::Integer);
    group.bench_function("closed form per step (integer)", |b| {
        b.iter(|| {
            let mut sum = 0i64;
            for trace in &traces {
                for k in 0..=trace.decision_count() {
                    if let Some(step) = trace.step(k) {
                        sum += i64::from(step.offset.x ^ step.offset.y);
                    }
                }
            }
            black_box(sum)
        })
    });
    group.finish();

    let pixels: u64 = traces.iter().map(CircleTrace::pixel_count).sum();
    let mut group = c.benchmark_group("midpoint circle, radii 1..=512, per distinct pixel");
    group.throughput(Throughput::Elements(pixels));
    group.bench_function("fast path (draw_circle)", |b| {
        b.iter(|| {
            let mut sum = 0i64;
            for trace in &traces {
                draw_circle(trace, &mut |p| sum += i64::from(p.x ^ p.y));
            }
            black_box(sum)
        })
    });
    group.finish();
}

criterion_group!(benches, bench_circles);
criterion_main!(benches);
