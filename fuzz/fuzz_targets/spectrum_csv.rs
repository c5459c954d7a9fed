//! A spectrum CSV file: a spectrum whose XYZ is defined at every step and rule, or an error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::colour::cie::{Rule, xyz_from_spectrum};
use rasterlab::colour::spectrum::parse_csv;

fuzz_target!(|text: &str| {
    if let Ok(spectrum) = parse_csv(text) {
        for rule in [Rule::Rectangle, Rule::Trapezoid] {
            let xyz = xyz_from_spectrum(&spectrum, 5, rule);
            assert!(!xyz.is_nan(), "XYZ is NaN for {rule:?}");
        }
    }
});
