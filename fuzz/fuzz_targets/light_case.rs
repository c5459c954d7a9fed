//! A `rasterlab light` case file: one clamped colour per vertex, or an error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::cli::light_case;

fuzz_target!(|text: &str| {
    if let Ok(colours) = light_case(text) {
        for c in colours {
            assert!(
                c.iter().all(|x| (0.0..=1.0).contains(x)),
                "colour {c:?} not clamped"
            );
        }
    }
});
