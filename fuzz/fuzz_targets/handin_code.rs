//! A hand-in code: read, or refused; a code that reads encodes back to one that reads the same.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::lessons::exercise::code;

fuzz_target!(|text: &str| {
    if let Ok(hand_in) = code::decode(text) {
        let again = code::encode(&hand_in.attempt, hand_in.seconds);
        let read = code::decode(&again).expect("an encoded attempt reads");
        assert_eq!(read, hand_in);
    }
});
