//! The midpoint line: the incremental fast path against the stepped iterator and the O(1)
//! closed form, on the same lines, so the cost of steppability is visible as a ratio.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::IVec2;
use rasterlab::accuracy::lines::segments;
use rasterlab::raster::line::{LineTrace, TieRule, draw_line};
use std::hint::black_box;

/// Lines in all octants within a 1024×1024 frame, from a fixed seed: the accuracy lesson's
/// segments, which the peers bench draws too.
fn lines(count: usize) -> Vec<(IVec2, IVec2)> {
    segments(count, 0x2545_f491)
}

fn bench_lines(c: &mut Criterion) {
    let lines = lines(256);
    let pixels: u64 = lines
        .iter()
        .map(|(a, b)| LineTrace::new(*a, *b, TieRule::Symmetric).pixel_count())
        .sum();
    let mut group = c.benchmark_group("midpoint line, 256 random lines in 1024²");
    group.throughput(Throughput::Elements(pixels));
    group.bench_function("fast path (draw_line)", |b| {
        b.iter(|| {
            let mut sum = 0i64;
            for (a, z) in &lines {
                draw_line(*a, *z, TieRule::Symmetric, &mut |p| {
                    sum += i64::from(p.x ^ p.y)
                });
            }
            black_box(sum)
        })
    });
    group.bench_function("stepped iterator (LineTrace::steps)", |b| {
        b.iter(|| {
            let mut sum = 0i64;
            for (a, z) in &lines {
                for s in LineTrace::new(*a, *z, TieRule::Symmetric).steps() {
                    sum += i64::from(s.pixel.x ^ s.pixel.y);
                }
            }
            black_box(sum)
        })
    });
    group.bench_function("closed form per step (LineTrace::step)", |b| {
        b.iter(|| {
            let mut sum = 0i64;
            for (a, z) in &lines {
                let trace = LineTrace::new(*a, *z, TieRule::Symmetric);
                for k in 0..trace.pixel_count() {
                    if let Some(s) = trace.step(k) {
                        sum += i64::from(s.pixel.x ^ s.pixel.y);
                    }
                }
            }
            black_box(sum)
        })
    });
    group.finish();
}

criterion_group!(benches, bench_lines);
criterion_main!(benches);
