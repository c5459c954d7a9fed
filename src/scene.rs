//! The scene the Illumination and Shading lessons render: objects with OpenGL materials, up to
//! eight lights, a camera, and the choices of shading, lighting technique, specular model,
//! overflow rule, output and display gamma (notes, sections 5.3–5.5).
//!
//! A scene is plain serde data, saved and loaded as RON. Every field but `version` may be left
//! out and then takes OpenGL's default (OpenGL 2.1, table 6.9–6.11), so a scene file lists only
//! what it changes.
//!
//! # Versions
//!
//! `version` is required and is [`SCENE_VERSION`] (1) for this format. A file without it, or
//! with a later version, is refused with a message that says so. When the format changes, the
//! version goes up and the old layout is kept as a frozen type (`scene::v1::Scene`) with a
//! `From<v1::Scene> for Scene` conversion; [`Scene::from_ron`] reads the version first and
//! parses with the matching type, so old files keep loading and are saved in the new format.
//!
//! # Invariant
//!
//! A scene that passed [`Scene::validate`] (every loaded scene has) renders without NaN or ∞:
//! every number is in its documented range (the `*_RANGE` constants; docs/ranges.md), counts
//! are in range, the whole is within the work budget ([`crate::budget`]), at most
//! [`MAX_LIGHTS`] lights, the camera
//! has a direction, and every OBJ file can be read and has faces. Relative OBJ paths in a
//! scene file are relative to the file's folder ([`Scene::load`]).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::space::{ANGLE_RANGE_DEG, COORDINATE_RANGE};

// The shapes live in their own module, below both this one and the mesh builder; they stay
// reachable here because a scene is where readers look for them.
pub use crate::shape::{MAX_TESSELLATION, Normals, Shape};

/// The scene file format written by this version of rasterlab.
pub const SCENE_VERSION: u32 = 1;

/// At most this many lights, as OpenGL 1.x guarantees (`GL_MAX_LIGHTS` ≥ 8).
pub const MAX_LIGHTS: usize = 8;

/// Largest shininess σ or spot exponent accepted (OpenGL stops at 128; the lessons go to 10⁴
/// and beyond to show pow underflow).
pub const MAX_EXPONENT: f64 = 1e6;

/// Colour components of materials, lights and the background: 0 (none) to 10, since a light
/// may be brighter than 1 to show the overflow rules.
pub const COLOUR_RANGE: std::ops::RangeInclusive<f64> = 0.0..=10.0;

/// The notes' coefficients k_i, k_a, k_d, k_s: 0 to 1.
pub const COEFFICIENT_RANGE: std::ops::RangeInclusive<f64> = 0.0..=1.0;

/// Attenuation constants k_c, k_l, k_q.
pub const ATTENUATION_RANGE: std::ops::RangeInclusive<f64> = 0.0..=100.0;

/// Display gamma γ.
pub const DISPLAY_GAMMA_RANGE: std::ops::RangeInclusive<f64> = 0.1..=10.0;

/// An RGBA colour in linear light; components are usually 0–1 but may exceed 1 (bright lights).
pub type Rgba = [f64; 4];

/// A whole scene, as saved in a `.ron` file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scene {
    /// The file format's version; [`SCENE_VERSION`] for scenes made by this program.
    pub version: u32,
    /// What is drawn, in order.
    pub objects: Vec<Object>,
    /// The lights, at most [`MAX_LIGHTS`]; in world space.
    pub lights: Vec<Light>,
    /// `M_a`, the light model's global ambient light (OpenGL default 0.2, 0.2, 0.2, 1); the
    /// notes' `I_a` in techniques #2–#7.
    pub global_ambient: Rgba,
    /// Whether `V` points from the surface to the eye (true) or is the constant (0, 0, 1) in eye
    /// space, an infinitely distant viewer (false, OpenGL's default).
    pub local_viewer: bool,
    /// Where the scene is seen from.
    pub camera: Camera,
    /// Flat, Gouraud or Phong shading.
    pub shading: Shading,
    /// Which of the notes' lighting formulas colours the surfaces.
    pub technique: Technique,
    /// `(R·V)^n` (the notes) or `(N·H)^n` (OpenGL); by default each technique's own.
    pub specular_model: SpecularModel,
    /// Clamp the notes' attenuation to 1, `min(1/(C + Ld + Qd²), 1)` as Foley does, in
    /// techniques #4–#7 (not in the OpenGL equation, which has no clamp). Off: the notes'
    /// formula, which brightens a light whose denominator is below 1.
    pub clamp_attenuation: bool,
    /// What happens to a colour component above 1.
    pub overflow: Overflow,
    /// Colour, grey, or black-and-white halftone.
    pub output: Output,
    /// Display gamma γ (0.1–10): intensities are raised to 1/γ before the sRGB encoding; 1 adds
    /// nothing to the standard encoding.
    pub gamma: f64,
    /// Cull triangles facing away from the camera (counter-clockwise triangles face it).
    pub cull_back_faces: bool,
    /// The colour of pixels no object covers, linear RGB.
    pub background: [f64; 3],
}

impl Default for Scene {
    fn default() -> Self {
        Scene {
            version: SCENE_VERSION,
            objects: Vec::new(),
            lights: Vec::new(),
            global_ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            camera: Camera::default(),
            shading: Shading::default(),
            technique: Technique::default(),
            specular_model: SpecularModel::default(),
            clamp_attenuation: false,
            overflow: Overflow::default(),
            output: Output::default(),
            gamma: 1.0,
            cull_back_faces: true,
            background: [0.0, 0.0, 0.0],
        }
    }
}

/// One object: a shape, where it is, and what it is made of.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Object {
    /// The mesh.
    pub shape: Shape,
    /// World from object: scale, then rotate, then translate.
    pub transform: Transform,
    /// The surface's reflectances.
    pub material: Material,
    /// Which vertex normals Gouraud and Phong shading use.
    pub normals: Normals,
}

/// Scale, then rotate about x, then y, then z, then translate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Transform {
    /// Translation, world units.
    pub translate: [f64; 3],
    /// Rotation angles about x, y and z, degrees, applied in that order.
    pub rotate_deg: [f64; 3],
    /// Scale factors along x, y and z; none may be 0.
    pub scale: [f64; 3],
}

impl Default for Transform {
    fn default() -> Self {
        Transform {
            translate: [0.0; 3],
            rotate_deg: [0.0; 3],
            scale: [1.0; 3],
        }
    }
}

impl Transform {
    /// The matrix taking object coordinates to world coordinates.
    pub fn world_from_object(&self) -> glam::DMat4 {
        use glam::{DMat4, DVec3};
        let [rx, ry, rz] = self.rotate_deg.map(f64::to_radians);
        DMat4::from_translation(DVec3::from(self.translate))
            * DMat4::from_rotation_z(rz)
            * DMat4::from_rotation_y(ry)
            * DMat4::from_rotation_x(rx)
            * DMat4::from_scale(DVec3::from(self.scale))
    }
}

/// A surface's reflectances: OpenGL's material (`O_e`, `O_a`, `O_d`, `O_s`, σ) and the notes'
/// scalar coefficients of techniques #1–#7.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Material {
    /// `O_e`, light the surface emits (OpenGL default 0, 0, 0, 1).
    pub emission: Rgba,
    /// `O_a`, ambient reflectance (default 0.2, 0.2, 0.2, 1).
    pub ambient: Rgba,
    /// `O_d`, diffuse reflectance (default 0.8, 0.8, 0.8, 1); its alpha is the lit alpha.
    pub diffuse: Rgba,
    /// `O_s`, specular reflectance (default 0, 0, 0, 1).
    pub specular: Rgba,
    /// σ (the notes' `n`), the specular exponent, 0 to [`MAX_EXPONENT`] (OpenGL default 0).
    pub shininess: f64,
    /// `k_i`, intrinsic brightness of technique #1 (0–1).
    pub k_i: f64,
    /// `k_a`, ambient reflection coefficient of techniques #2–#7 (0–1).
    pub k_a: f64,
    /// `k_d`, diffuse reflection coefficient of techniques #3–#7 (0–1).
    pub k_d: f64,
    /// `k_s`, specular reflection coefficient of techniques #6 and #7 (0–1).
    pub k_s: f64,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            emission: [0.0, 0.0, 0.0, 1.0],
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
            k_i: 0.8,
            k_a: 1.0,
            k_d: 1.0,
            k_s: 1.0,
        }
    }
}

/// A light source, OpenGL's fields. Defaults are those of `GL_LIGHT0` (white diffuse and
/// specular), since a light listed in a scene is meant to shine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Light {
    /// A disabled light costs nothing and adds nothing.
    pub enabled: bool,
    /// Directional (at infinity) or positional.
    pub kind: LightKind,
    /// For a positional light its world position; for a directional light the direction
    /// *towards* the light (OpenGL's position with w = 0). Default (0, 0, 1).
    pub position: [f64; 3],
    /// `I_a`, the light's ambient intensity (default 0, 0, 0, 1).
    pub ambient: Rgba,
    /// `I_d` (the notes' `I_p`), diffuse intensity (default 1, 1, 1, 1).
    pub diffuse: Rgba,
    /// `I_s`, specular intensity (default 1, 1, 1, 1).
    pub specular: Rgba,
    /// `k_c`, constant attenuation (≥ 0, default 1).
    pub k_c: f64,
    /// `k_l`, linear attenuation per world unit (≥ 0, default 0).
    pub k_l: f64,
    /// `k_q`, quadratic attenuation per square world unit (≥ 0, default 0).
    pub k_q: f64,
    /// The spot's axis, world space (default 0, 0, −1); need not be unit length.
    pub spot_direction: [f64; 3],
    /// The spot exponent `e`, 0 to [`MAX_EXPONENT`] (default 0).
    pub spot_exponent: f64,
    /// The spot's half-angle in degrees, 0–90, or 180 for no spot (default 180).
    pub spot_cutoff_deg: f64,
}

impl Default for Light {
    fn default() -> Self {
        Light {
            enabled: true,
            kind: LightKind::Directional,
            position: [0.0, 0.0, 1.0],
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: [1.0; 4],
            specular: [1.0; 4],
            k_c: 1.0,
            k_l: 0.0,
            k_q: 0.0,
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff_deg: 180.0,
        }
    }
}

/// Where a light is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum LightKind {
    /// Infinitely far away: `L` is the same everywhere and there is no attenuation.
    #[default]
    Directional,
    /// At a point: `L` points from the surface to it and attenuation applies.
    Positional,
}

/// The camera: a look-at view and a perspective projection.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Camera {
    /// The eye's position, world space.
    pub eye: [f64; 3],
    /// The point looked at; must differ from `eye`.
    pub target: [f64; 3],
    /// Which way is up; must not be parallel to the line of sight.
    pub up: [f64; 3],
    /// Field of view in degrees, 1–179: vertical for a wide picture, across the smaller side
    /// for a tall one ([`Camera::clip_from_view`]).
    pub fov_y_deg: f64,
    /// Distance to the near clipping plane, world units, > 0.
    pub near: f64,
    /// Distance to the far clipping plane, world units, > `near`.
    pub far: f64,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            eye: [0.0, 0.0, 5.0],
            target: [0.0; 3],
            up: [0.0, 1.0, 0.0],
            fov_y_deg: 40.0,
            near: 0.1,
            far: 100.0,
        }
    }
}

/// Where the lighting model is evaluated (notes §5.5).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Shading {
    /// Once per triangle, with its face normal at its centroid.
    Flat,
    /// Once per vertex; colours are interpolated along edges and spans.
    Gouraud,
    /// Normals are interpolated and the model is evaluated at every pixel.
    #[default]
    Phong,
}

/// The lighting formulas of the notes, §5.3: techniques #1–#7 and the full OpenGL equation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Technique {
    /// #1: `I = k_i`, intrinsic brightness.
    T1,
    /// #2: `I = I_a k_a`, ambient light.
    T2,
    /// #3: `I = i_a k_a + I_p k_d max(N·L, 0)`, Lambertian reflection.
    T3,
    /// #4: #3 with attenuation `f = 1/(C + L d + Q d²)`.
    T4,
    /// #5: #4 per colour channel with the object's diffuse colour `O_dλ`.
    T5,
    /// #6: #5 plus a white specular term `k_s (R·V)^n`.
    T6,
    /// #7: #6 with the object's specular colour `O_sλ`.
    T7,
    /// OpenGL 1.x fixed-function lighting (OpenGL 2.1 §2.14.1), with spot lights and emission.
    #[default]
    OpenGl,
}

/// A material field that a technique may read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MaterialInput {
    /// `k_i`.
    Ki,
    /// `k_a`.
    Ka,
    /// `k_d`.
    Kd,
    /// `k_s`.
    Ks,
    /// The shininess σ (n).
    Shininess,
    /// `O_e`.
    Emission,
    /// `O_a`.
    Ambient,
    /// `O_d`.
    Diffuse,
    /// `O_s`.
    Specular,
}

impl MaterialInput {
    /// Every material field a technique may read.
    pub const ALL: [MaterialInput; 9] = [
        MaterialInput::Ki,
        MaterialInput::Ka,
        MaterialInput::Kd,
        MaterialInput::Ks,
        MaterialInput::Shininess,
        MaterialInput::Emission,
        MaterialInput::Ambient,
        MaterialInput::Diffuse,
        MaterialInput::Specular,
    ];
}

impl Technique {
    /// Whether this technique's formula reads `input` at all: the notes' techniques take the
    /// scalar coefficients (and from #5 on the object's colours), OpenGL takes only the
    /// colours. A control for an input the technique does not read cannot change the picture.
    pub fn reads(self, input: MaterialInput) -> bool {
        use MaterialInput as M;
        use Technique as T;
        match input {
            M::Ki => self == T::T1,
            M::Ka => !matches!(self, T::T1 | T::OpenGl),
            M::Kd => matches!(self, T::T3 | T::T4 | T::T5 | T::T6 | T::T7),
            M::Ks => matches!(self, T::T6 | T::T7),
            M::Shininess => matches!(self, T::T6 | T::T7 | T::OpenGl),
            M::Emission | M::Ambient => self == T::OpenGl,
            M::Diffuse => matches!(self, T::T5 | T::T6 | T::T7 | T::OpenGl),
            M::Specular => matches!(self, T::T7 | T::OpenGl),
        }
    }

    /// All techniques, in the notes' order.
    pub const ALL: [Technique; 8] = [
        Technique::T1,
        Technique::T2,
        Technique::T3,
        Technique::T4,
        Technique::T5,
        Technique::T6,
        Technique::T7,
        Technique::OpenGl,
    ];

    /// The lesson's name, e.g. "Technique #3" or "OpenGL".
    pub fn label(self) -> &'static str {
        match self {
            Technique::T1 => "Technique #1",
            Technique::T2 => "Technique #2",
            Technique::T3 => "Technique #3",
            Technique::T4 => "Technique #4",
            Technique::T5 => "Technique #5",
            Technique::T6 => "Technique #6",
            Technique::T7 => "Technique #7",
            Technique::OpenGl => "OpenGL",
        }
    }
}

/// How the specular highlight's brightness is measured.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SpecularModel {
    /// Each formula as written: `(R·V)^n` in the notes' techniques #6 and #7, `(N·H)^σ` in the
    /// OpenGL equation, as OpenGL computes it.
    #[default]
    ByTechnique,
    /// Phong lighting: `(R·V)^n`, the notes' formula, in every technique.
    Phong,
    /// Blinn–Phong: `(N·H)^n` with `H = normalize(L + V)`, what OpenGL computes, in every
    /// technique. A highlight of the same size needs about four times the Phong exponent.
    BlinnPhong,
}

impl SpecularModel {
    /// The model `technique` is evaluated with: [`SpecularModel::Phong`] or
    /// [`SpecularModel::BlinnPhong`], never [`SpecularModel::ByTechnique`].
    pub fn for_technique(self, technique: Technique) -> SpecularModel {
        match (self, technique) {
            (SpecularModel::ByTechnique, Technique::OpenGl) => SpecularModel::BlinnPhong,
            (SpecularModel::ByTechnique, _) => SpecularModel::Phong,
            (model, _) => model,
        }
    }
}

/// What happens when a colour component exceeds 1 (notes §5.4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Overflow {
    /// Each component above 1 becomes 1 (cheap; shifts hue towards white).
    #[default]
    Clamp,
    /// All three components are divided by the largest when it exceeds 1 (keeps hue).
    ScaleToMax,
}

/// What the pixels show.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Output {
    /// Linear RGB, encoded as sRGB.
    #[default]
    Colour,
    /// Luminance `Y = 0.2126 R + 0.7152 G + 0.0722 B` (linear light).
    Grey,
    /// Black and white, by the Halftoning lesson's clustered-dot ordered dithering of the
    /// luminance with `n × n` patterns (`n` 2–8, giving n² + 1 levels; notes §5.1).
    Bilevel {
        /// The pattern size.
        n: u32,
    },
}

impl Scene {
    /// Parses a scene file. A malformed file's message names the line and column; a missing
    /// or future `version`, an unknown field or an out-of-range value is refused with a
    /// message that says what to change.
    ///
    /// OBJ file paths are read relative to the working directory; [`Scene::load`] reads them
    /// relative to the scene file.
    pub fn from_ron(text: &str) -> Result<Scene, Error> {
        let scene = Scene::parse_ron(text)?;
        scene.validate()?;
        Ok(scene)
    }

    /// [`Scene::from_ron`] without the validation.
    fn parse_ron(text: &str) -> Result<Scene, Error> {
        /// Only the version, read before the rest so that the layout can depend on it.
        #[derive(Deserialize)]
        #[serde(rename = "Scene")]
        struct VersionOnly {
            #[serde(default)]
            version: u32,
        }
        let probe: VersionOnly = ron::from_str(text).map_err(ron_error)?;
        match probe.version {
            0 => {
                return Err(Error::Input(format!(
                    "the scene file has no version (or version 0); add `version: {SCENE_VERSION},` \
                     as its first field"
                )));
            }
            v if v > SCENE_VERSION => {
                return Err(Error::Input(format!(
                    "the scene file is version {v}, newer than this rasterlab reads \
                     (up to {SCENE_VERSION}); open it with a newer rasterlab"
                )));
            }
            _ => {}
        }
        let scene: Scene = ron::from_str(text).map_err(ron_error)?;
        Ok(scene)
    }

    /// The scene as a RON file, readable by [`Scene::from_ron`].
    pub fn to_ron(&self) -> String {
        let config = ron::ser::PrettyConfig::new()
            .struct_names(true)
            .indentor("    ");
        // Serialising plain structs of numbers, strings and enums into a String cannot fail.
        ron::ser::to_string_pretty(self, config).unwrap_or_default()
    }

    /// Reads, parses and validates a scene file. A relative OBJ path in it is taken relative to
    /// the folder of the scene file (and stored joined to that folder), so a scene and its
    /// meshes can move together; absolute paths and built-in asset names are kept as they are.
    pub fn load(path: &Path) -> Result<Scene, Error> {
        // Bounded: a scene file picked by mistake may be anything.
        let text = crate::input::read_text(path)?;
        Scene::from_ron_bytes(text.as_bytes(), path)
    }

    /// [`Scene::load`] of a file's bytes (a browser hands over bytes, not paths): `path` names
    /// the file in messages and is the folder relative OBJ paths are read from.
    pub fn from_ron_bytes(bytes: &[u8], path: &Path) -> Result<Scene, Error> {
        let text = std::str::from_utf8(bytes)
            .map_err(|e| Error::file(path, format!("not a text file ({e})")))?;
        let mut scene = Scene::parse_ron(text).map_err(|e| Error::file(path, e))?;
        let folder = path.parent().unwrap_or(Path::new(""));
        for object in &mut scene.objects {
            if let Shape::Obj { asset } = &mut object.shape
                && !is_built_in_asset(asset)
                && Path::new(asset.as_str()).is_relative()
            {
                *asset = folder.join(asset.as_str()).to_string_lossy().into_owned();
            }
        }
        scene.validate().map_err(|e| Error::file(path, e))?;
        Ok(scene)
    }

    /// Each object's shape, in order.
    pub fn shapes(&self) -> impl ExactSizeIterator<Item = &Shape> {
        self.objects.iter().map(|o| &o.shape)
    }

    /// Writes the scene to `path` atomically (a temporary file renamed into place).
    pub fn save(&self, path: &Path) -> Result<(), Error> {
        crate::export::write_atomic(path, self.to_ron().as_bytes())
    }

    /// Checks every number and count (see the module's invariant) and reads and parses every
    /// OBJ file (built-in assets are known good); the message names the field, or the object
    /// and the file.
    pub fn validate(&self) -> Result<(), Error> {
        self.validate_values()?;
        let mut triangles = crate::budget::scene_cost(self.shapes()).triangles;
        for (i, object) in self.objects.iter().enumerate() {
            if let Shape::Obj { asset } = &object.shape
                && !is_built_in_asset(asset)
            {
                let mesh = crate::shade::mesh::Mesh::for_shape(&object.shape, Normals::Mesh)
                    .map_err(|e| Error::Input(format!("object {i}: OBJ file {e}")))?;
                triangles = triangles.saturating_add(mesh.triangles.len() as u64);
                crate::budget::check_triangles(triangles)?;
            }
        }
        Ok(())
    }

    /// [`Scene::validate`] without reading OBJ files, for the renderer, which builds every mesh
    /// anyway and reports a bad file then: the work budget ([`crate::budget`]) first, so that
    /// a scene far too big is refused before anything is made from it.
    pub(crate) fn validate_values(&self) -> Result<(), Error> {
        crate::budget::check_scene(self.shapes())?;
        if self.lights.len() > MAX_LIGHTS {
            return Err(Error::Input(format!(
                "the scene has {} lights; at most {MAX_LIGHTS} are allowed (as in OpenGL)",
                self.lights.len()
            )));
        }
        within("global_ambient", &self.global_ambient, COLOUR_RANGE)?;
        within("background", &self.background, COLOUR_RANGE)?;
        in_range("gamma", self.gamma, DISPLAY_GAMMA_RANGE)?;
        if let Output::Bilevel { n } = self.output
            && !crate::achromatic::halftone::N_RANGE.contains(&n)
        {
            let range = crate::achromatic::halftone::N_RANGE;
            return Err(Error::Input(format!(
                "the halftone pattern size n is {n}; it must be {}–{} (the Halftoning lesson's \
                 clustered-dot patterns)",
                range.start(),
                range.end()
            )));
        }
        self.camera.validate()?;
        for (i, object) in self.objects.iter().enumerate() {
            object
                .validate()
                .map_err(|e| Error::Input(format!("object {i}: {e}")))?;
        }
        for (i, light) in self.lights.iter().enumerate() {
            light
                .validate()
                .map_err(|e| Error::Input(format!("light {i}: {e}")))?;
        }
        Ok(())
    }
}

/// `v · 2^−e` with `2^e` the largest component's binade, so the largest component is 1–2; `v`
/// itself when it is zero or not finite.
fn power_of_two_scaled(v: glam::DVec3) -> glam::DVec3 {
    let m = v.abs().max_element();
    if !(m > 0.0 && m.is_finite()) {
        return v;
    }
    // m ≥ 2^−1074, so e is −1074 to 1023 and 2^−e (up to 2^1074) is split in two factors
    // that are each representable.
    let e = m.log2().floor() as i32;
    let half = -e / 2;
    v * 2f64.powi(half) * 2f64.powi(-e - half)
}

/// Whether `asset` names a mesh built into rasterlab rather than a file.
fn is_built_in_asset(asset: &str) -> bool {
    crate::shade::mesh::BUILT_IN_ASSETS
        .iter()
        .any(|(name, _)| *name == asset)
}

fn ron_error(e: ron::error::SpannedError) -> Error {
    Error::Input(format!(
        "scene file, line {}, column {}: {}",
        e.span.start.line, e.span.start.col, e.code
    ))
}

/// Every value of `values` within `range`, or a message naming the field, the value and the
/// range.
fn within(field: &str, values: &[f64], range: std::ops::RangeInclusive<f64>) -> Result<(), Error> {
    values
        .iter()
        .try_for_each(|&value| in_range(field, value, range.clone()))
}

fn in_range(field: &str, value: f64, range: std::ops::RangeInclusive<f64>) -> Result<(), Error> {
    crate::lessons::within(field, value, range).map_err(Error::Input)
}

fn count(field: &str, value: u32, min: u32) -> Result<(), Error> {
    if (min..=MAX_TESSELLATION).contains(&value) {
        Ok(())
    } else {
        Err(Error::Input(format!(
            "{field} is {value}; it must be {min}–{MAX_TESSELLATION}"
        )))
    }
}

impl Camera {
    /// The unit line of sight and the up vector scaled by a power of two to a largest
    /// component in 1–2 (zero stays zero), for a look-at matrix.
    ///
    /// `‖target − eye‖` and `‖f × up‖` overflow for coordinates near 10¹⁵⁴ and beyond, which
    /// would make both directions 0 (and the matrix NaN). Scaling by a power of two first is
    /// exact, so for every ordinary camera the result is bit for bit what normalising directly
    /// gives.
    fn sight_and_up(&self) -> (glam::DVec3, glam::DVec3) {
        let sight = glam::DVec3::from(self.target) - glam::DVec3::from(self.eye);
        (
            power_of_two_scaled(sight).normalize_or_zero(),
            power_of_two_scaled(glam::DVec3::from(self.up)),
        )
    }

    /// The camera's `view_from_world`: a right-handed look-at.
    pub fn view_from_world(&self) -> glam::DMat4 {
        let (sight, up) = self.sight_and_up();
        glam::DMat4::look_to_rh(glam::DVec3::from(self.eye), sight, up)
    }

    /// The camera's `clip_from_view` for a `width × height` picture: OpenGL's perspective
    /// with the picture's aspect ratio, the near plane at z = −near mapping to NDC z = −1.
    ///
    /// The field of view spans the picture's smaller side: the vertical one, as OpenGL's
    /// `gluPerspective` takes it, for a picture as wide as it is tall or wider; the horizontal
    /// one for a taller picture (a phone held upright), so that what a wide picture frames is
    /// never cut at the sides of a narrow one.
    pub fn clip_from_view(&self, width: u32, height: u32) -> glam::DMat4 {
        let aspect = f64::from(width.max(1)) / f64::from(height.max(1));
        let fov = self.fov_y_deg.to_radians();
        let fov_y = if aspect < 1.0 {
            2.0 * ((fov / 2.0).tan() / aspect).atan()
        } else {
            fov
        };
        glam::DMat4::perspective_rh_gl(fov_y, aspect, self.near, self.far)
    }

    fn validate(&self) -> Result<(), Error> {
        within("camera eye", &self.eye, COORDINATE_RANGE)?;
        within("camera target", &self.target, COORDINATE_RANGE)?;
        within("camera up", &self.up, COORDINATE_RANGE)?;
        in_range("camera fov_y_deg", self.fov_y_deg, 1.0..=179.0)?;
        let near_ok = self.near.is_finite() && self.near > 0.0;
        let far_ok = self.far.is_finite() && self.far > self.near;
        if !near_ok || !far_ok {
            return Err(Error::Input(format!(
                "camera near {} and far {} must satisfy 0 < near < far",
                crate::num::general(self.near, 6),
                crate::num::general(self.far, 6)
            )));
        }
        let sight = glam::DVec3::from(self.target) - glam::DVec3::from(self.eye);
        if sight.length() < 1e-12 {
            return Err(Error::Input(
                "the camera's eye and target are the same point".into(),
            ));
        }
        let (f, up) = self.sight_and_up();
        let up_ok = up != glam::DVec3::ZERO && f.cross(up.normalize()).length() > 1e-9;
        if !up_ok {
            return Err(Error::Input(
                "the camera's up vector is zero or along the line of sight".into(),
            ));
        }
        Ok(())
    }
}

impl Object {
    fn validate(&self) -> Result<(), Error> {
        match &self.shape {
            Shape::Sphere { stacks, slices } => {
                count("sphere stacks", *stacks, 2)?;
                count("sphere slices", *slices, 3)?;
            }
            Shape::Torus {
                major,
                minor,
                rings,
                sides,
            } => {
                in_range("torus major", *major, 1e-6..=1e6)?;
                in_range("torus minor", *minor, 1e-6..=1e6)?;
                count("torus rings", *rings, 3)?;
                count("torus sides", *sides, 3)?;
            }
            Shape::Obj { asset } if asset.trim().is_empty() => {
                return Err(Error::Input("the OBJ asset name is empty".into()));
            }
            Shape::Cube | Shape::Plane | Shape::Obj { .. } => {}
        }
        let t = &self.transform;
        within("translate", &t.translate, COORDINATE_RANGE)?;
        within("rotate_deg", &t.rotate_deg, ANGLE_RANGE_DEG)?;
        within("scale", &t.scale, -1e9..=1e9)?;
        if t.scale.iter().any(|s| s.abs() < 1e-9) {
            return Err(Error::Input(
                "scale flattens the object; each factor must be at least 1e-9 in size".into(),
            ));
        }
        let m = &self.material;
        within("emission", &m.emission, COLOUR_RANGE)?;
        within("ambient", &m.ambient, COLOUR_RANGE)?;
        within("diffuse", &m.diffuse, COLOUR_RANGE)?;
        within("specular", &m.specular, COLOUR_RANGE)?;
        in_range("shininess", m.shininess, 0.0..=MAX_EXPONENT)?;
        for (name, k) in [
            ("k_i", m.k_i),
            ("k_a", m.k_a),
            ("k_d", m.k_d),
            ("k_s", m.k_s),
        ] {
            in_range(name, k, COEFFICIENT_RANGE)?;
        }
        Ok(())
    }
}

impl Light {
    fn validate(&self) -> Result<(), Error> {
        within("position", &self.position, COORDINATE_RANGE)?;
        within("ambient", &self.ambient, COLOUR_RANGE)?;
        within("diffuse", &self.diffuse, COLOUR_RANGE)?;
        within("specular", &self.specular, COLOUR_RANGE)?;
        within("spot_direction", &self.spot_direction, COORDINATE_RANGE)?;
        if self.kind == LightKind::Directional && self.position == [0.0; 3] {
            return Err(Error::Input(
                "a directional light needs a non-zero direction".into(),
            ));
        }
        for (name, k) in [("k_c", self.k_c), ("k_l", self.k_l), ("k_q", self.k_q)] {
            in_range(name, k, ATTENUATION_RANGE)?;
        }
        in_range("spot_exponent", self.spot_exponent, 0.0..=MAX_EXPONENT)?;
        let cutoff = self.spot_cutoff_deg;
        if !(cutoff == 180.0 || (0.0..=90.0).contains(&cutoff)) {
            return Err(Error::Input(format!(
                "spot_cutoff_deg is {}; it must be 0–90, or 180 for no spot (as in OpenGL)",
                crate::num::general(cutoff, 6)
            )));
        }
        if cutoff != 180.0 && self.spot_direction == [0.0; 3] {
            return Err(Error::Input(
                "a spot light needs a non-zero spot_direction".into(),
            ));
        }
        Ok(())
    }
}

/// The scenes shipped in `assets/scenes/`: (file stem, what it shows, RON text).
const PRESET_FILES: [(&str, &str, &str); 21] = [
    (
        "phong_sphere",
        "A Phong-shaded sphere of 6,048 triangles lit by three coloured lights.",
        include_str!("../assets/scenes/phong_sphere.ron"),
    ),
    (
        "techniques",
        "The notes' techniques #1–#7 on one sphere and one positional light: step the technique.",
        include_str!("../assets/scenes/techniques.ron"),
    ),
    (
        "attenuation_brightens",
        "Technique #4 with C = 0.5: the notes' f = 1/(C + Ld + Qd²) exceeds 1 near the light, \
         so #4 brightens the near side of the sphere; clamp the attenuation to take it away.",
        include_str!("../assets/scenes/attenuation_brightens.ron"),
    ),
    (
        "gouraud_misses",
        "A large triangle with a light over its middle: Phong shading shows the highlight, \
         Gouraud shading misses it (the vertices see none).",
        include_str!("../assets/scenes/gouraud_misses.ron"),
    ),
    (
        "mach_bands",
        "A low-poly flat-shaded sphere: the eye exaggerates each step between faces.",
        include_str!("../assets/scenes/mach_bands.ron"),
    ),
    (
        "flat_curved",
        "Flat shading assumes the polygon is really flat: on a coarse sphere each face gets one \
         normal and the facets show.",
        include_str!("../assets/scenes/flat_curved.ron"),
    ),
    (
        "flat_near_light",
        "Flat shading assumes the light is infinitely far: a lamp just above a square lights \
         its middle, but each triangle gets one N·L.",
        include_str!("../assets/scenes/flat_near_light.ron"),
    ),
    (
        "flat_near_viewer",
        "Flat shading assumes the viewer is infinitely far: a close local viewer sees a \
         highlight that one V per triangle cannot place.",
        include_str!("../assets/scenes/flat_near_viewer.ron"),
    ),
    (
        "eight_lights",
        "Eight bright lights summing far past 1: compare clamp and scale-to-max.",
        include_str!("../assets/scenes/eight_lights.ron"),
    ),
    (
        "spot_light",
        "A spot light on a tessellated floor: cutoff, exponent and the sharp boundary.",
        include_str!("../assets/scenes/spot_light.ron"),
    ),
    (
        "light_at_surface",
        "Hard case: a positional light exactly on the surface, where L is undefined.",
        include_str!("../assets/scenes/light_at_surface.ron"),
    ),
    (
        "zero_attenuation",
        "Hard case: k_c = k_l = k_q = 0, so 1/(k_c + k_l d + k_q d²) divides by zero.",
        include_str!("../assets/scenes/zero_attenuation.ron"),
    ),
    (
        "grazing",
        "Hard case: light at N·L = 0 across the floor, and grazing just above it.",
        include_str!("../assets/scenes/grazing.ron"),
    ),
    (
        "shininess_zero",
        "Hard case: shininess 0, so (N·H)⁰ = 1 everywhere the light reaches.",
        include_str!("../assets/scenes/shininess_zero.ron"),
    ),
    (
        "shininess_huge",
        "Hard case: shininess 10⁴, a highlight smaller than a pixel and pow underflow to 0.",
        include_str!("../assets/scenes/shininess_huge.ron"),
    ),
    (
        "viewer_on_surface",
        "Hard case: a local viewer whose eye lies on the floor, where V is undefined.",
        include_str!("../assets/scenes/viewer_on_surface.ron"),
    ),
    (
        "slivers",
        "Hard case: zero-area and sliver triangles, which must neither crash nor leave NaN.",
        include_str!("../assets/scenes/slivers.ron"),
    ),
    (
        "cancelling_normals",
        "Hard case: a vertex whose face normals cancel, so the averaged normal has no direction.",
        include_str!("../assets/scenes/cancelling_normals.ron"),
    ),
    (
        "teapot",
        "The Utah teapot (Newell's 32 Bézier patches), Gouraud-shaded brass.",
        include_str!("../assets/scenes/teapot.ron"),
    ),
    (
        "phong_versus_blinn",
        "Blinn–Phong (N·H)^n with n = 80; tick side by side to see Phong (R·V)^n with n = 20 \
         beside it, the same highlight.",
        include_str!("../assets/scenes/phong_versus_blinn.ron"),
    ),
    (
        "spot_cutoff_edge",
        "Hard case: points exactly on the spot cone's boundary, where the factor jumps to 0.",
        include_str!("../assets/scenes/spot_cutoff_edge.ron"),
    ),
];

/// The shipped scenes: (name, what it shows, scene), in the lessons' order.
pub fn presets() -> Vec<(&'static str, &'static str, Scene)> {
    parsed_presets().to_vec()
}

/// The shipped scenes, parsed the first time they are asked for: the scene header asks every
/// frame it is drawn, drags included, and parsing twenty RON files each time cost more than the
/// frame's other work.
fn parsed_presets() -> &'static [(&'static str, &'static str, Scene)] {
    static PARSED: std::sync::OnceLock<Vec<(&'static str, &'static str, Scene)>> =
        std::sync::OnceLock::new();
    PARSED.get_or_init(|| {
        PRESET_FILES
            .iter()
            .filter_map(|&(name, description, text)| {
                // Every shipped preset is parsed by `every_preset_parses_and_validates`, so none
                // is dropped here in practice; a broken one is skipped rather than crashing the
                // app.
                Scene::from_ron(text).ok().map(|s| (name, description, s))
            })
            .collect()
    })
}

/// The shipped scene called `name`, if there is one.
pub fn preset(name: &str) -> Option<Scene> {
    parsed_presets()
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|(_, _, s)| s.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_field_of_view_spans_the_smaller_side_of_the_picture() {
        let camera = Camera::default();
        let half = (camera.fov_y_deg.to_radians() / 2.0).tan();
        // A point on the edge of the field of view, 5 units in front of the eye.
        let ndc = |width, height, p: glam::DVec3| {
            let c = camera.clip_from_view(width, height) * p.extend(1.0);
            c.truncate() / c.w
        };
        let up = glam::DVec3::new(0.0, 5.0 * half, -5.0);
        let side = glam::DVec3::new(5.0 * half, 0.0, -5.0);
        assert!((ndc(400, 200, up).y - 1.0).abs() < 1e-12, "wide: vertical");
        assert!(
            (ndc(200, 200, up).y - 1.0).abs() < 1e-12,
            "square: vertical"
        );
        assert!(
            (ndc(200, 400, side).x - 1.0).abs() < 1e-12,
            "tall: horizontal"
        );
        assert!(
            ndc(200, 400, up).y < 1.0,
            "tall: more shown above and below"
        );
    }

    #[test]
    fn every_preset_parses_and_validates() {
        for (name, _, text) in PRESET_FILES {
            if let Err(e) = Scene::from_ron(text) {
                panic!("preset {name}: {e}");
            }
        }
        assert_eq!(presets().len(), PRESET_FILES.len());
    }

    #[test]
    fn a_scene_round_trips_through_ron() {
        for (name, _, scene) in presets() {
            let text = scene.to_ron();
            let back = Scene::from_ron(&text).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
            assert_eq!(back, scene, "{name}");
        }
    }

    #[test]
    fn missing_fields_take_opengl_defaults() {
        let scene = Scene::from_ron("(version: 1, lights: [(kind: Positional)])").unwrap();
        assert_eq!(scene.global_ambient, [0.2, 0.2, 0.2, 1.0]);
        let light = &scene.lights[0];
        assert_eq!((light.k_c, light.k_l, light.k_q), (1.0, 0.0, 0.0));
        assert_eq!(light.spot_cutoff_deg, 180.0);
        assert_eq!(Material::default().diffuse, [0.8, 0.8, 0.8, 1.0]);
    }

    #[test]
    fn a_malformed_file_names_line_and_column() {
        let err = Scene::from_ron("(\n  version: 1,\n  gamma: ,\n)").unwrap_err();
        let message = err.to_string();
        assert!(message.contains("line 3"), "{message}");
        assert!(message.contains("column"), "{message}");
    }

    #[test]
    fn a_wrong_type_names_line_and_column() {
        let err = Scene::from_ron("(\n version: 1,\n shading: Smooth,\n)").unwrap_err();
        assert!(err.to_string().contains("line 3"), "{err}");
    }

    #[test]
    fn an_unknown_field_is_refused() {
        let err = Scene::from_ron("(version: 1, gama: 2.0)").unwrap_err();
        assert!(err.to_string().contains("gama"), "{err}");
    }

    #[test]
    fn version_errors_say_what_to_do() {
        let missing = Scene::from_ron("(gamma: 1.0)").unwrap_err().to_string();
        assert!(missing.contains("no version"), "{missing}");
        let future = Scene::from_ron("(version: 7)").unwrap_err().to_string();
        assert!(
            future.contains("version 7") && future.contains("newer"),
            "{future}"
        );
        let zero = Scene::from_ron("(version: 0)").unwrap_err().to_string();
        assert!(zero.contains("0"), "{zero}");
    }

    #[test]
    fn technique_labels_are_distinct() {
        let labels: std::collections::HashSet<_> =
            Technique::ALL.iter().map(|t| t.label()).collect();
        assert_eq!(labels.len(), Technique::ALL.len());
        assert_eq!(Technique::T3.label(), "Technique #3");
    }

    #[test]
    fn a_far_camera_is_not_said_to_look_along_its_up_vector() {
        let camera = Camera {
            eye: [1e6, 0.0, 0.0],
            target: [-1e6, 0.0, 0.0],
            ..Camera::default()
        };
        camera.validate().unwrap();
        let (f, up) = camera.sight_and_up();
        assert_eq!(f, glam::DVec3::NEG_X);
        assert_eq!(up, glam::DVec3::Y);
        let view = camera.view_from_world();
        assert!(view.is_finite(), "{view}");
        let tiny_up = Camera {
            up: [0.0, 1e-300, 1e-300],
            ..Camera::default()
        };
        tiny_up.validate().unwrap();
        let along = Camera {
            up: [0.0, 0.0, -1e-300],
            ..Camera::default()
        };
        let err = along.validate().unwrap_err().to_string();
        assert!(err.contains("along the line of sight"), "{err}");
        // Scaling by a power of two changes no bit of an ordinary camera's matrix.
        let ordinary = Camera {
            eye: [0.3, 1.7, 4.9],
            target: [0.1, -0.2, 0.05],
            up: [0.1, 1.0, 0.0],
            ..Camera::default()
        };
        let eye = glam::DVec3::from(ordinary.eye);
        let direct = glam::DMat4::look_at_rh(
            eye,
            glam::DVec3::from(ordinary.target),
            glam::DVec3::from(ordinary.up),
        );
        assert_eq!(ordinary.view_from_world(), direct);
    }

    #[test]
    fn more_than_eight_lights_are_refused() {
        let lights = ["()"; 9].join(", ");
        let err = Scene::from_ron(&format!("(version: 1, lights: [{lights}])")).unwrap_err();
        assert!(err.to_string().contains("at most 8"), "{err}");
    }

    #[test]
    fn out_of_range_values_name_the_field() {
        let cases = [
            ("(version: 1, gamma: 0.0)", "gamma"),
            (
                "(version: 1, lights: [(spot_cutoff_deg: 120.0)])",
                "spot_cutoff_deg",
            ),
            ("(version: 1, lights: [(k_q: -1.0)])", "k_q"),
            (
                "(version: 1, objects: [(shape: Sphere(stacks: 1, slices: 8))])",
                "stacks",
            ),
            ("(version: 1, camera: (eye: (0.0, 0.0, 0.0)))", "same point"),
            ("(version: 1, output: Bilevel(n: 0))", "halftone"),
            ("(version: 1, output: Bilevel(n: 1))", "2–8"),
            ("(version: 1, output: Bilevel(n: 16))", "2–8"),
            (
                "(version: 1, camera: (eye: (0.0, 0.0, 1e308), target: (0.0, 0.0, -1e308)))",
                "camera eye is 1e308; it must be between -1000000 and 1000000",
            ),
            (
                "(version: 1, lights: [(diffuse: (1e300, 0, 0, 1), position: (0, 0, 1e308))])",
                "light 0: position is 1e308",
            ),
            (
                "(version: 1, objects: [(material: (k_d: 2.0))])",
                "k_d is 2",
            ),
            (
                "(version: 1, objects: [(transform: (rotate_deg: (0, 1e9, 0)))])",
                "360",
            ),
        ];
        for (text, field) in cases {
            let err = Scene::from_ron(text).unwrap_err().to_string();
            assert!(err.contains(field), "{text}: {err}");
        }
    }

    #[test]
    fn a_missing_malformed_or_faceless_obj_is_refused_at_load() {
        let dir = std::env::temp_dir().join(format!("rasterlab-obj-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("s.ron");
        std::fs::write(
            &path,
            "(version: 1, objects: [(), (shape: Obj(asset: \"mesh.obj\"))])",
        )
        .unwrap();
        let err = Scene::load(&path).unwrap_err().to_string();
        assert!(
            err.contains("object 1") && err.contains("mesh.obj") && err.contains("s.ron"),
            "{err}"
        );
        let mesh = dir.join("mesh.obj");
        for (text, needle) in [
            ("v 0 0 0\nv 1 x 0\n", "OBJ line 2"),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\n",
                "the OBJ has no faces (f lines)",
            ),
        ] {
            std::fs::write(&mesh, text).unwrap();
            let err = Scene::load(&path).unwrap_err().to_string();
            assert!(err.contains("object 1") && err.contains(needle), "{err}");
        }
        // Found next to the scene file, not in the working directory.
        std::fs::write(&mesh, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let scene = Scene::load(&path).unwrap();
        assert_eq!(
            scene.objects[1].shape,
            Shape::Obj {
                asset: mesh.to_string_lossy().into_owned()
            }
        );
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            Scene::from_ron(&text).is_err(),
            "relative to the working directory"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn save_and_load_agree() {
        let dir = std::env::temp_dir().join(format!("rasterlab-scene-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("s.ron");
        let scene = preset("phong_sphere").unwrap();
        scene.save(&path).unwrap();
        assert_eq!(Scene::load(&path).unwrap(), scene);
        std::fs::write(&path, "(version: 1, gamma: oops)").unwrap();
        let err = Scene::load(&path).unwrap_err().to_string();
        assert!(err.contains("s.ron") && err.contains("line 1"), "{err}");
        let from_bytes = Scene::from_ron_bytes(b"(version: 1, gamma: oops)", &path);
        assert_eq!(from_bytes.unwrap_err().to_string(), err);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn bytes_are_read_as_a_file_is() {
        let scene = preset("phong_sphere").unwrap();
        let named = Path::new("picked.ron");
        let read = Scene::from_ron_bytes(scene.to_ron().as_bytes(), named).unwrap();
        assert_eq!(read, scene);
        let binary = Scene::from_ron_bytes(&[0x89, b'P', 0xff], named).unwrap_err();
        let message = binary.to_string();
        assert!(
            message.contains("picked.ron") && !message.contains('\n'),
            "{message}"
        );
    }
}
