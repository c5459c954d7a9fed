//! The cost-of-accuracy topics' main variants under criterion, on the same inputs as
//! `rasterlab bench`, and the per-lesson readout (which must stay well under 100 ms).

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use rasterlab::accuracy::circles::{CircleMethod, plotted};
use rasterlab::accuracy::lines::{LineVariant, segments};
use rasterlab::accuracy::shading::scene;
use rasterlab::accuracy::transforms::{drift, product_workload};
use rasterlab::accuracy::{Topic, readout};
use rasterlab::achromatic::halftone::{GreyImage, Method, halftone};
use rasterlab::colour::cie::{Rule, xyz_from_spectrum};
use rasterlab::colour::spectrum::Spectrum;
use rasterlab::raster::circle::CircleVariant;
use rasterlab::scene::Shading;
use rasterlab::shade::render::render;

fn lines(c: &mut Criterion) {
    let segments = segments(100, 0x11_2e5);
    let mut group = c.benchmark_group("accuracy: lines, 100 random segments");
    for variant in [
        LineVariant::SlopeIntercept,
        LineVariant::DdaF64,
        LineVariant::Midpoint,
        LineVariant::Wu,
    ] {
        group.bench_function(variant.name(), |b| {
            b.iter(|| {
                segments
                    .iter()
                    .map(|&(a, z)| variant.pixels(a, z).len())
                    .sum::<usize>()
            })
        });
    }
    group.finish();
}

fn circles(c: &mut Criterion) {
    let mut group = c.benchmark_group("accuracy: circles, radius 1 to 128");
    for method in [
        CircleMethod::SqrtPerColumn,
        CircleMethod::Parametric(512),
        CircleMethod::Midpoint(CircleVariant::Integer),
        CircleMethod::Midpoint(CircleVariant::SecondOrder),
    ] {
        group.bench_function(method.name(), |b| {
            b.iter(|| {
                (1..=128)
                    .filter_map(|r| plotted(method, r).map(|p| p.len()))
                    .sum::<usize>()
            })
        });
    }
    group.finish();
}

fn transforms(c: &mut Criterion) {
    let (m, points) = product_workload(10_000, 0x7_2a45);
    let m32 = m.as_mat4();
    let mut group = c.benchmark_group("accuracy: transforms");
    group.throughput(Throughput::Elements(points.len() as u64));
    group.bench_function("f32 product", |b| {
        b.iter(|| {
            points
                .iter()
                .map(|p| m32.transform_point3(*p))
                .sum::<glam::Vec3>()
        })
    });
    group.bench_function("f64 product", |b| {
        b.iter(|| {
            points
                .iter()
                .map(|p| m.transform_point3(p.as_dvec3()))
                .sum::<glam::DVec3>()
        })
    });
    group.throughput(Throughput::Elements(10_000));
    for (name, f32_arithmetic, renormalize) in [
        ("f32 rotation", true, false),
        ("f64 rotation, Gram–Schmidt every 100", false, true),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| drift(black_box(10_000), f32_arithmetic, renormalize))
        });
    }
    group.finish();
}

fn shading(c: &mut Criterion) {
    let mut group = c.benchmark_group("accuracy: shading, 96², sphere 16×32");
    for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
        let scene = scene(shading, 16);
        group.bench_function(format!("{shading:?}"), |b| {
            b.iter(|| render(&scene, 96, 96).map(|r| r.counters.fragments))
        });
    }
    group.finish();
}

fn colour(c: &mut Criterion) {
    let spectrum = Spectrum::BlackBody { kelvin: 6500.0 };
    let mut group = c.benchmark_group("accuracy: CIE integration, 6500 K");
    for step in [1, 5, 10] {
        group.bench_function(format!("{step} nm trapezoid"), |b| {
            b.iter(|| xyz_from_spectrum(&spectrum, black_box(step), Rule::Trapezoid))
        });
    }
    group.finish();
}

fn halftoning(c: &mut Criterion) {
    let image = GreyImage::test_chart(128, 128).expect("a valid size");
    let mut group = c.benchmark_group("accuracy: halftone, 128²");
    group.throughput(Throughput::Elements(128 * 128));
    for method in Method::ALL {
        group.bench_function(method.name(), |b| {
            b.iter(|| halftone(&image, method, 4, &mut |_| true).map(|b| b.map(|b| b.ink.len())))
        });
    }
    group.finish();
}

fn readouts(c: &mut Criterion) {
    let mut group = c.benchmark_group("accuracy: readout (one variant, quick)");
    group.sample_size(10);
    for (topic, variant) in [
        (Topic::Lines, "tiny-skia"),
        (Topic::Circles, "parametric 8R"),
        (Topic::Transforms, "f64 rotation"),
        (Topic::Shading, "phong 16×32"),
        (Topic::Colour, "1 nm trapezoid"),
        (Topic::Halftone, "Floyd–Steinberg"),
    ] {
        group.bench_function(format!("{} {variant}", topic.name()), |b| {
            b.iter(|| readout(topic, variant).map(|r| r.ns_per_item))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20);
    targets = lines, circles, transforms, shading, colour, halftoning, readouts
}
criterion_main!(benches);
