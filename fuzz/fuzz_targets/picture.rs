//! A picture file's bytes (PNG or JPEG, as opened or dropped in the Achromatic lesson): a grey
//! image whose every pixel is a linear intensity in 0–1, or an error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::achromatic::halftone::{GreyImage, picture_from_bytes};

fuzz_target!(|bytes: &[u8]| {
    let picture = picture_from_bytes(bytes, std::path::Path::new("fuzzed.png"));
    if let Ok(image) = picture.and_then(|p| GreyImage::from_image(&p)) {
        assert_eq!(
            image.pixels.len() as u64,
            u64::from(image.width) * u64::from(image.height)
        );
        assert!(image.pixels.iter().all(|p| (0.0..=1.0).contains(p)));
    }
});
