//! A deck file or a deck's link: a deck whose link, when short enough to be read as one, reads
//! back to the same deck; or an error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::link::MAX_LINK_BYTES;
use rasterlab::link::deck::Deck;

fuzz_target!(|text: &str| {
    for opened in [Deck::from_ron(text), Deck::from_link(text)].into_iter().flatten() {
        let deck = opened.deck();
        let link = deck.link();
        if link.len() <= MAX_LINK_BYTES {
            let back = Deck::from_link(&link).expect("a written deck link reads");
            assert_eq!(back.deck(), deck, "the deck round-trips through its link");
        }
    }
});
