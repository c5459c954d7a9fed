//! The product notation typed into `rasterlab transform`: factors and their product, or an error
//! whose column lies within the text.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::space::expr::{parse, product};

fuzz_target!(|text: &str| {
    match parse(text) {
        Ok(factors) => {
            let _ = product(&factors);
        }
        Err(e) => assert!(
            e.column <= text.chars().count() + 1,
            "column {} past the end",
            e.column
        ),
    }
});
