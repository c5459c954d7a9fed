//! The f32 lanes against the f64 reference: at most one 8-bit level apart on every preset
//! under every technique and specular model, and close in linear light on random lights,
//! materials and points, the hard cases among them.

use glam::DVec3;
use proptest::prelude::*;
use rasterlab::scene::{
    Light, LightKind, Material, Overflow, Shading, SpecularModel, Technique, presets,
};
use rasterlab::shade::lanes::{self, LANES, Lanes, Points};
use rasterlab::shade::lighting::{EyeLight, Shader, TermCounts, Terms, apply_overflow};
use rasterlab::shade::plan::Precision;
use rasterlab::shade::render::{Rendering, render};

/// The largest difference of any channel of any pixel, in 8-bit levels.
fn levels_apart(a: &[u8], b: &[u8]) -> u8 {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

#[test]
fn every_preset_in_lanes_is_within_one_level_of_the_reference() {
    let (mut interpolated, mut phong_pixels) = (0, 0);
    for (name, _, preset) in presets() {
        for shading in [Shading::Flat, Shading::Gouraud, Shading::Phong] {
            for technique in Technique::ALL {
                for model in [SpecularModel::Phong, SpecularModel::BlinnPhong] {
                    let mut scene = preset.clone();
                    scene.shading = shading;
                    scene.technique = technique;
                    scene.specular_model = model;
                    let lanes = render(&scene, 64, 48).unwrap();
                    let reference = Rendering::new(scene.clone(), 64, 48)
                        .precision(Precision::Reference)
                        .run()
                        .unwrap();
                    let apart = levels_apart(lanes.pixmap.data(), reference.pixmap.data());
                    // Flat shading copies a face's colour: nothing per pixel to round.
                    let most = if shading == Shading::Flat { 0 } else { 1 };
                    assert!(
                        apart <= most,
                        "{name}, {shading:?}, {technique:?}, {model:?}: {apart} levels apart"
                    );
                    // The same pixels overflow (Gouraud's lanes leave out the plane of a
                    // triangle whose corners do not).
                    assert!(
                        lanes.overflow == reference.overflow,
                        "{name}, {shading:?}, {technique:?}, {model:?}: overflow map"
                    );
                    interpolated += lanes.counters.colour_interpolations;
                    phong_pixels += lanes.counters.pixel_lightings;
                }
            }
        }
    }
    // The test compares something: the presets interpolate and light many pixels in lanes.
    assert!(phong_pixels > 100_000, "{phong_pixels} pixels lit");
    assert!(interpolated > 100_000, "{interpolated} pixels interpolated");
}

#[test]
fn the_plan_says_which_arithmetic_lights_the_pixels() {
    let (_, _, scene) = presets().into_iter().next().unwrap();
    let mut scene = scene;
    scene.shading = Shading::Phong;
    let lanes = render(&scene, 16, 16).unwrap();
    let reference = Rendering::new(scene.clone(), 16, 16)
        .precision(Precision::Reference)
        .run()
        .unwrap();
    assert!(
        lanes
            .plan
            .to_table()
            .contains("per-pixel lighting: f32, 8 lanes")
    );
    scene.shading = Shading::Gouraud;
    let gouraud = render(&scene, 16, 16).unwrap().plan.to_table();
    assert!(
        gouraud.contains("colour interpolation: f32, 8 lanes"),
        "{gouraud}"
    );
    assert!(!gouraud.contains("per-pixel lighting"), "{gouraud}");
    scene.shading = Shading::Phong;
    assert!(
        reference
            .plan
            .to_table()
            .contains("per-pixel lighting: f64 (reference)")
    );
}

#[test]
fn numbers_beyond_f32_take_the_reference() {
    let light = EyeLight::from_scene(
        &Light {
            kind: LightKind::Positional,
            position: [1e300, 0.0, 0.0],
            ..Light::default()
        },
        0,
        &glam::DMat4::IDENTITY,
    );
    let shader = Shader::opengl(
        &Material::default(),
        DVec3::splat(0.2),
        &[light],
        SpecularModel::BlinnPhong,
        true,
    );
    assert!(Lanes::new(&shader, 1.0).is_none());
    assert!(Lanes::new(&shader_at([1.0, 2.0, 3.0]), 1e30).is_none());
    assert!(Lanes::new(&shader_at([1.0, 2.0, 3.0]), 10.0).is_some());
}

fn shader_at(position: [f64; 3]) -> Shader {
    let light = EyeLight::from_scene(
        &Light {
            position,
            ..Light::default()
        },
        0,
        &glam::DMat4::IDENTITY,
    );
    Shader::opengl(
        &Material::default(),
        DVec3::splat(0.2),
        &[light],
        SpecularModel::BlinnPhong,
        true,
    )
}

/// Whether `L` and `V` at `p` are so nearly opposite that the half vector's direction is
/// the rounding of their sum (`|L + V|` below 10⁻²: an f32 unit vector is off by 10⁻⁷, which
/// turns `H` by 10⁻⁵ there). Both arithmetics are right to their precision and may tell
/// different highlights; only a back face shows such a point. (Exactly opposite, both say
/// `H = 0`: `lighting::half_vector`.)
fn nearly_opposite(light: &Light, p: DVec3, n: DVec3, local_viewer: bool) -> bool {
    let position = DVec3::from(light.position);
    let l = match light.kind {
        LightKind::Positional => (position - p).try_normalize().unwrap_or(n),
        _ => position.normalize_or_zero(),
    };
    let v = if local_viewer {
        (-p).try_normalize().unwrap_or(n)
    } else {
        DVec3::Z
    };
    let h = (l + v).length();
    h > 0.0 && h < 1e-2
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        -10.0..10.0f64,
        Just(0.0),
        // Near the light and near the eye: the lengths that divide.
        -1e-3..1e-3f64,
    ]
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    [coordinate(), coordinate(), coordinate()]
}

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(300))]

    /// Each lane gives the reference's colour within 1e-4 of the larger of 1 and the
    /// colour, whatever the light, the material and the points (a point on the light, at
    /// the eye, a zero normal among them).
    #[test]
    fn lanes_light_as_the_reference_does(
        light in point(),
        positional in any::<bool>(),
        spot in prop_oneof![Just(180.0), 5.0..90.0f64],
        k in [0.0..2.0f64, 0.0..1.0f64, 0.0..1.0f64],
        shininess in prop_oneof![Just(0.0), Just(1.0), 1.0..128.0f64, (1u32..200).prop_map(f64::from)],
        local_viewer in any::<bool>(),
        blinn in any::<bool>(),
        technique in prop::sample::select(Technique::ALL.to_vec()),
        points in prop::collection::vec((point(), point()), LANES),
    ) {
        let scene_light = Light {
            kind: if positional { LightKind::Positional } else { LightKind::Directional },
            position: light,
            spot_cutoff_deg: spot,
            spot_direction: [-light[0], -light[1], -light[2]],
            spot_exponent: 2.0,
            k_c: k[0].max(0.1),
            k_l: k[1],
            k_q: k[2],
            ..Light::default()
        };
        let eye = EyeLight::from_scene(&scene_light, 0, &glam::DMat4::IDENTITY);
        let material = Material { shininess, ..Material::default() };
        let model = if blinn { SpecularModel::BlinnPhong } else { SpecularModel::Phong };
        let shader = Shader::new(
            technique,
            &material,
            DVec3::splat(0.2),
            &[eye],
            &[Terms::ALL],
            &[true],
            model,
            local_viewer,
        );
        let lanes = Lanes::new(&shader, 20.0).unwrap();
        let mut batch = Points::default();
        for (i, (p, n)) in points.iter().enumerate() {
            for k in 0..3 {
                batch.p[k][i] = p[k] as f32;
                batch.n[k][i] = n[k] as f32;
            }
        }
        let got = lanes.shade(&batch, LANES, &mut TermCounts::default(), None);
        for i in 0..LANES {
            // The reference at the very f32 inputs the lanes saw.
            let p = DVec3::from(batch.p.map(|c| f64::from(c[i])));
            let n = DVec3::from(batch.n.map(|c| f64::from(c[i]))).normalize_or_zero();
            if blinn && nearly_opposite(&scene_light, p, n, local_viewer) {
                continue;
            }
            let want = shader.shade(p, n, &mut TermCounts::default());
            let got = DVec3::from(got.map(|c| f64::from(c[i])));
            let tolerance = 1e-4 * want.abs().max_element().max(1.0);
            prop_assert!(
                (got - want).abs().max_element() <= tolerance,
                "lane {i}: {:?} against {:?}", got, want
            );
        }
    }
}

#[test]
fn a_scene_beyond_f32_is_lit_by_the_reference_and_its_plan_says_so() {
    let (_, _, mut scene) = presets().into_iter().next().unwrap();
    scene.shading = Shading::Phong;
    scene.lights[0].kind = LightKind::Positional;
    scene.lights[0].position = [1e5, 1e5, 1e5];
    let lanes = render(&scene, 24, 24).unwrap();
    let reference = Rendering::new(scene.clone(), 24, 24)
        .precision(Precision::Reference)
        .run()
        .unwrap();
    assert!(lanes.pixmap.data() == reference.pixmap.data());
    assert!(
        lanes
            .plan
            .to_table()
            .contains("per-pixel lighting: f64 (reference)")
    );
}

/// A scale factor: none, or up to a thousandfold either way.
fn stretch() -> impl Strategy<Value = f64> {
    prop_oneof![Just(1.0), 1e-3..1e3f64]
}

proptest! {
    #![proptest_config(crate::proptest_config_with_cases(48))]

    /// The lanes on hard geometry: a sphere or cube stretched to slivers, far away or through
    /// the near plane, seen at a grazing angle. Nothing panics, every pixel is opaque, and the
    /// lanes stay within one level of the reference but for the odd pixel of a sliver steep
    /// enough for f32's 24 bits to show.
    #[test]
    fn hard_geometry_in_lanes_stays_near_the_reference(
        shading in prop::sample::select(vec![Shading::Flat, Shading::Gouraud, Shading::Phong]),
        cube in any::<bool>(),
        scale in [stretch(), stretch(), stretch()],
        rotate in [-90.0..90.0f64, -90.0..90.0f64, -90.0..90.0f64],
        distance in prop_oneof![Just(0.0), -2.9..-2.0f64, -1e4..-10.0f64],
    ) {
        let mut scene = rasterlab::scene::preset("phong_sphere").unwrap();
        scene.shading = shading;
        scene.objects.truncate(1);
        let object = &mut scene.objects[0];
        if cube {
            object.shape = rasterlab::scene::Shape::Cube;
        }
        object.transform.scale = scale;
        object.transform.rotate_deg = rotate;
        object.transform.translate = [0.0, 0.0, distance];
        let (Ok(lanes), Ok(reference)) = (render(&scene, 48, 36), Rendering::new(scene.clone(), 48, 36).precision(Precision::Reference).run()) else {
            return Err(TestCaseError::fail("the scene renders"));
        };
        let (a, b) = (lanes.pixmap.data(), reference.pixmap.data());
        prop_assert!(a.chunks_exact(4).all(|px| px[3] == 255));
        let far = a
            .chunks_exact(4)
            .zip(b.chunks_exact(4))
            .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 1))
            .count();
        prop_assert!(far <= 4, "{far} pixels more than a level apart");
    }
}

/// A sum of light, the hard ones among them.
fn sum() -> impl Strategy<Value = f32> {
    prop_oneof![
        -1.0..3.0f32,
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(-0.0)
    ]
}

proptest! {
    #![proptest_config(crate::proptest_config())]
    /// The lanes' overflow rule is the reference's (`lighting::apply_overflow`), NaN, ∞ and
    /// negative sums among the inputs.
    #[test]
    fn the_lanes_overflow_rule_is_the_reference_s(
        sums in prop::collection::vec([sum(), sum(), sum()], LANES),
        scale in any::<bool>(),
    ) {
        let rule = if scale { Overflow::ScaleToMax } else { Overflow::Clamp };
        let lanes_sums: [[f32; LANES]; 3] = std::array::from_fn(|k| std::array::from_fn(|i| sums[i][k]));
        let (colours, over) = lanes::apply_overflow(&lanes_sums, rule);
        for (i, s) in sums.iter().enumerate() {
            let (want, want_over) = apply_overflow(DVec3::from(s.map(f64::from)), rule);
            prop_assert_eq!(over[i], want_over, "lane {}", i);
            for k in 0..3 {
                let got = f64::from(colours[k][i]);
                prop_assert!((got - want[k]).abs() <= 1e-6, "lane {} channel {}: {} against {}", i, k, got, want[k]);
            }
        }
    }
}
