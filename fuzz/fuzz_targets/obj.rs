//! An OBJ file: a mesh whose every index is in range, or an error.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rasterlab::shade::mesh::Mesh;

fuzz_target!(|text: &str| {
    if let Ok(mesh) = Mesh::from_obj(text) {
        for t in &mesh.triangles {
            for &i in t {
                assert!(
                    (i as usize) < mesh.positions.len(),
                    "index {i} out of range"
                );
            }
        }
    }
});
