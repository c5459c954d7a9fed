//! A scene file as a user might write or break it: parsing and validation return a scene or an
//! error, and a scene that is accepted writes back to RON that is accepted again.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::scene::Scene;

fuzz_target!(|text: &str| {
    if let Ok(scene) = Scene::from_ron(text) {
        let again = Scene::from_ron(&scene.to_ron());
        assert!(
            again.is_ok(),
            "an accepted scene wrote RON that is refused: {again:?}"
        );
    }
});
