//! A render asked for and made in another instance of the program, as text and bytes: the
//! browser's render worker is a second copy of the app's wasm on a thread of its own, sharing
//! no memory with the page (sharing would need headers a static host may not send).
//!
//! An [`Order`] carries the scene as JSON (quicker to write and read than its RON file, a
//! cost the page pays for every picture of a drag), checked again on arrival as a scene file
//! is. A [`Parcel`] carries what the screen shows and says of the finished render: the
//! pixels, the overflow map, the plan, the counters, whether it was a re-shade, and its time.
//! The visibility buffer and the light factors stay where the render was made, for that side's
//! next re-shade; a received render is probed by rasterizing the probed pixel's row.

use std::time::Duration;

use serde::{Deserialize, Serialize};
use tiny_skia::{IntSize, Pixmap};

use super::{Counters, Render};
use crate::error::Error;
use crate::scene::Scene;
use crate::shade::plan::Plan;

/// A render asked for: the scene at `width × height`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Order {
    pub scene: Scene,
    pub width: u32,
    pub height: u32,
}

impl Order {
    /// The order as one line of text.
    pub fn to_text(&self) -> String {
        // A checked scene holds finite numbers, strings and enums: it always serialises.
        serde_json::to_string(self).unwrap_or_default()
    }

    /// Reads [`Order::to_text`]'s line; the scene is checked as a scene file is.
    pub fn from_text(text: &str) -> Result<Order, Error> {
        let order: Order = serde_json::from_str(text)
            .map_err(|e| Error::Input(format!("a render order that cannot be read: {e}")))?;
        order.scene.validate()?;
        Ok(order)
    }
}

/// What the parcel's header says.
#[derive(Serialize, Deserialize)]
enum Header {
    Made(Box<Made>),
    Refused(String),
}

/// What the header says of a finished render.
#[derive(Serialize, Deserialize)]
struct Made {
    width: u32,
    height: u32,
    plan: Plan,
    counters: Counters,
    reshaded: bool,
    elapsed_ns: u64,
}

/// A finished render (or why there is none) as a header line and two byte arrays.
#[derive(Clone, Debug, PartialEq)]
pub struct Parcel {
    pub header: String,
    /// The picture's RGBA bytes.
    pub pixels: Vec<u8>,
    /// One byte a pixel, 1 where the colour's sum exceeded 1; empty when none did.
    pub overflow: Vec<u8>,
}

impl Parcel {
    /// The parcel of `render`, its pixels copied: the maker keeps the render for its next
    /// re-shade.
    pub fn of(render: &Render) -> Parcel {
        let header = Header::Made(Box::new(Made {
            width: render.pixmap.width(),
            height: render.pixmap.height(),
            plan: render.plan.clone(),
            counters: render.counters,
            reshaded: render.reshaded,
            elapsed_ns: u64::try_from(render.elapsed.as_nanos()).unwrap_or(u64::MAX),
        }));
        let overflow = if render.overflow.iter().any(|&o| o) {
            render.overflow.iter().map(|&o| u8::from(o)).collect()
        } else {
            Vec::new()
        };
        Parcel {
            header: serde_json::to_string(&header).unwrap_or_default(),
            pixels: render.pixmap.data().to_vec(),
            overflow,
        }
    }

    /// The parcel of a render that was refused, with the refusal's one line.
    pub fn refused(message: &str) -> Parcel {
        Parcel {
            header: serde_json::to_string(&Header::Refused(message.to_owned())).unwrap_or_default(),
            pixels: Vec::new(),
            overflow: Vec::new(),
        }
    }

    /// The render of `scene` the parcel holds, without its buffers; `Err` with the maker's
    /// refusal, or with what is wrong with a damaged parcel.
    pub fn open(self, scene: Scene) -> Result<Render, String> {
        let damaged = |what: &str| format!("the render worker sent a damaged picture ({what})");
        let header: Header =
            serde_json::from_str(&self.header).map_err(|e| damaged(&e.to_string()))?;
        let Made {
            width,
            height,
            plan,
            counters,
            reshaded,
            elapsed_ns,
        } = match header {
            Header::Refused(message) => return Err(message),
            Header::Made(made) => *made,
        };
        let pixels = width as usize * height as usize;
        if self.pixels.len() != 4 * pixels {
            return Err(damaged("its size"));
        }
        let overflow = match self.overflow.len() {
            0 => vec![false; pixels],
            n if n == pixels => self.overflow.iter().map(|&o| o != 0).collect(),
            _ => return Err(damaged("its overflow map")),
        };
        let size = IntSize::from_wh(width, height).ok_or_else(|| damaged("its size"))?;
        let pixmap = Pixmap::from_vec(self.pixels, size).ok_or_else(|| damaged("its size"))?;
        Ok(Render {
            pixmap,
            scene,
            plan,
            counters,
            reshaded,
            overflow,
            visibility: None,
            factors: None,
            elapsed: Duration::from_nanos(elapsed_ns),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shade::render::Rendering;
    use glam::IVec2;

    fn render(scene: &Scene, w: u32, h: u32) -> Render {
        Rendering::new(scene.clone(), w, h).run().unwrap()
    }

    fn sphere() -> Scene {
        crate::scene::preset("phong_sphere").unwrap()
    }

    #[test]
    fn every_shipped_scene_reads_back_as_ordered() {
        for (name, _, scene) in crate::scene::presets() {
            let order = Order {
                scene,
                width: 64,
                height: 48,
            };
            assert_eq!(Order::from_text(&order.to_text()).unwrap(), order, "{name}");
        }
    }

    #[test]
    fn a_damaged_order_is_refused_in_one_line() {
        let mut bad = Order {
            scene: sphere(),
            width: 8,
            height: 8,
        };
        // Past the scene's own check, as a file with this value is refused.
        bad.scene.lights[0].k_c = -1.0;
        let bad = bad.to_text();
        for text in ["", "{", r#"{"scene":1,"width":1,"height":1}"#, &bad] {
            let message = Order::from_text(text).unwrap_err().to_string();
            assert!(!message.is_empty() && !message.contains('\n'), "{message}");
        }
    }

    #[test]
    fn a_received_render_shows_and_says_what_the_made_one_does() {
        // The near side exceeds 1, so the overflow map has pixels set.
        let scene = crate::scene::preset("attenuation_brightens").unwrap();
        let made = render(&scene, 40, 30);
        assert!(made.overflow.iter().any(|&o| o));
        let got = Parcel::of(&made).open(scene).unwrap();
        assert_eq!(got.pixmap.data(), made.pixmap.data());
        assert_eq!(got.overflow, made.overflow);
        assert_eq!(got.plan, made.plan);
        assert_eq!(got.counters, made.counters);
        assert_eq!(got.reshaded, made.reshaded);
        assert_eq!(got.elapsed, made.elapsed);
        assert_eq!(got.summary(), made.summary());
        assert!(got.visibility.is_none());
    }

    #[test]
    fn a_received_render_probes_as_the_made_one_does() {
        let scene = sphere();
        let made = render(&scene, 40, 30);
        let got = Parcel::of(&made).open(scene).unwrap();
        for pixel in [
            IVec2::new(20, 15),
            IVec2::new(0, 0),
            IVec2::new(13, 9),
            IVec2::new(40, 3),
        ] {
            assert_eq!(got.probe(pixel), made.probe(pixel), "at {pixel}");
        }
        assert!(made.probe(IVec2::new(20, 15)).is_some());
    }

    #[test]
    fn a_refusal_arrives_as_its_line_and_a_damaged_parcel_is_named() {
        let scene = sphere();
        let refused = Parcel::refused("the scene is too big");
        assert_eq!(
            refused.open(scene.clone()).unwrap_err(),
            "the scene is too big"
        );
        let mut cut = Parcel::of(&render(&scene, 8, 8));
        cut.pixels.pop();
        assert!(cut.open(scene.clone()).unwrap_err().contains("damaged"));
        let mut garbled = Parcel::of(&render(&scene, 8, 8));
        garbled.header = "{".into();
        assert!(garbled.open(scene).unwrap_err().contains("damaged"));
    }
}
