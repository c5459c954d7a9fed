//! A whole scene in a few characters: the shipped preset nearest to it, plus what differs.
//!
//! `scene=phong_sphere` is that preset unchanged; `scene=phong_sphere~<patch>` changes it, and
//! `scene=~<patch>` changes [`Scene::default`] — each as [`super::v1`] keeps it, so a link made
//! today means the same scene after the shipped files change. The patch is JSON, deflated and
//! written in base64url (RFC 4648 §5, no padding): an object patches the fields (or, for an
//! array, the elements) it names, and a one-element array `[v]` replaces the value with `v`.
//! The encoder tries every preset and keeps the shortest, so an edited preset costs about as
//! much as its edits, and every preset is its own name.
//!
//! Reading checks everything: the base name, the base64, an inflated size of at most
//! [`MAX_PATCH_BYTES`], the patch's shape, the scene's fields (unknown ones are refused) and
//! [`Scene::validate_values`]; an OBJ mesh must be one of the built-in ones, since a link must
//! not read files on the machine that opens it.

use serde_json::{Map, Value};

use super::v1;
use crate::scene::{Scene, Shape};
use crate::shade::mesh::BUILT_IN_ASSETS;

/// The most a patch may inflate to: a scene with eight lights and many objects is a few
/// kilobytes of JSON; anything far larger is not a scene.
pub const MAX_PATCH_BYTES: usize = 64 * 1024;

/// The scene as link text.
pub fn write(scene: &Scene) -> String {
    let target = to_value(scene);
    let mut best: Option<String> = None;
    let default = ("", v1::default_scene());
    let named = v1::scenes().iter().map(|(n, s)| (*n, s));
    for (name, base) in std::iter::once(default).chain(named) {
        let text = match diff(&to_value(base), &target) {
            None => name.to_owned(),
            Some(patch) => {
                format!("{name}~{}", super::text::pack(patch.to_string().as_bytes()))
            }
        };
        if best.as_ref().is_none_or(|b| text.len() < b.len()) {
            best = Some(text);
        }
    }
    best.unwrap_or_default()
}

/// Reads [`write`]'s text back, or says what is wrong with it.
pub fn read(text: &str) -> Result<Scene, String> {
    let (name, patch) = match text.split_once('~') {
        Some((name, patch)) => (name, Some(patch)),
        None => (text, None),
    };
    let base = if name.is_empty() {
        v1::default_scene()
    } else {
        v1::scene(name)
            .ok_or_else(|| format!("no prepared scene is called {}", crate::num::quote(name)))?
    };
    let Some(patch) = patch else {
        return Ok(base.clone());
    };
    let json = super::text::unpack(patch, MAX_PATCH_BYTES, "the scene's data")?;
    let patch: Value = serde_json::from_slice(&json)
        .map_err(|_| "the scene's data is damaged (not the JSON of a patch)")?;
    let mut value = to_value(base);
    apply(&mut value, &patch)?;
    let scene: Scene = serde_json::from_value(value).map_err(|e| format!("the scene: {e}"))?;
    scene.validate_values().map_err(|e| e.to_string())?;
    for object in &scene.objects {
        if let Shape::Obj { asset } = &object.shape
            && !BUILT_IN_ASSETS.iter().any(|(name, _)| name == asset)
        {
            return Err(format!(
                "the scene names the mesh file '{asset}': a link carries only built-in meshes"
            ));
        }
    }
    Ok(scene)
}

fn to_value(scene: &Scene) -> Value {
    // A scene is plain data (numbers, strings, enums), which serde_json always represents;
    // non-finite numbers, which it cannot, are refused by validation before a scene is linked.
    serde_json::to_value(scene).unwrap_or(Value::Null)
}

/// The patch that turns `base` into `target`, or `None` if they are equal.
fn diff(base: &Value, target: &Value) -> Option<Value> {
    if base == target {
        return None;
    }
    let fields: Map<String, Value> = match (base, target) {
        (Value::Object(a), Value::Object(b)) if a.keys().eq(b.keys()) => b
            .iter()
            .filter_map(|(key, t)| diff(&a[key], t).map(|p| (key.clone(), p)))
            .collect(),
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => a
            .iter()
            .zip(b)
            .enumerate()
            .filter_map(|(i, (a, b))| diff(a, b).map(|p| (i.to_string(), p)))
            .collect(),
        _ => return Some(Value::Array(vec![target.clone()])),
    };
    Some(Value::Object(fields))
}

/// Applies a [`diff`] patch, refusing one that does not fit `value`.
fn apply(value: &mut Value, patch: &Value) -> Result<(), String> {
    match patch {
        Value::Array(replacement) if replacement.len() == 1 => {
            *value = replacement[0].clone();
            Ok(())
        }
        Value::Object(fields) => {
            for (key, patch) in fields {
                let slot = match value {
                    Value::Object(map) => map.get_mut(key),
                    Value::Array(items) => key.parse::<usize>().ok().and_then(|i| items.get_mut(i)),
                    _ => None,
                };
                let slot = slot.ok_or_else(|| format!("the scene has no field '{key}'"))?;
                apply(slot, patch)?;
            }
            Ok(())
        }
        _ => Err("the scene's data is damaged (not a patch)".to_owned()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_is_its_name() {
        for (name, _, scene) in crate::scene::presets() {
            assert_eq!(write(&scene), name);
            assert_eq!(read(name).unwrap(), scene);
        }
    }

    #[test]
    fn an_edited_preset_costs_about_its_edits() {
        let mut scene = crate::scene::preset("phong_sphere").unwrap();
        scene.objects[0].material.shininess = 5.0;
        scene.lights[1].diffuse = [1.0, 0.0, 0.0, 1.0];
        let text = write(&scene);
        assert!(text.starts_with("phong_sphere~"), "{text}");
        assert!(text.len() < 150, "{} characters: {text}", text.len());
        assert_eq!(read(&text).unwrap(), scene);
    }

    #[test]
    fn damaged_scenes_are_refused_with_a_reason() {
        let mut scene = crate::scene::preset("teapot").unwrap();
        scene.gamma = 2.0;
        let text = write(&scene);
        assert!(read(&text[..text.len() - 3]).is_err(), "cut short");
        assert!(read("nowhere").unwrap_err().contains("'nowhere'"));
        assert!(read("teapot~%%%").unwrap_err().contains("base64url"));
        assert!(read("teapot~ab+c").unwrap_err().contains("base64url"));
        assert!(read("teapot~abcde").unwrap_err().contains("base64url"));
        let patch = |json: &str| format!("teapot~{}", crate::link::text::pack(json.as_bytes()));
        assert!(
            read(&patch(r#"{"gamma":[-1.0]}"#))
                .unwrap_err()
                .contains("gamma")
        );
        assert!(
            read(&patch(r#"{"nonsense":[1]}"#))
                .unwrap_err()
                .contains("nonsense")
        );
        assert!(read(&patch(r#"{"lights":{"99":[1]}}"#)).is_err());
        assert!(
            read(&patch(r#"{"gamma":"x"}"#))
                .unwrap_err()
                .contains("patch")
        );
        let file = r#"{"objects":{"0":{"shape":[{"Obj":{"asset":"/etc/passwd"}}]}}}"#;
        assert!(read(&patch(file)).unwrap_err().contains("built-in"));
        let bomb = format!(r#"{{"gamma":[{}1]}}"#, " ".repeat(MAX_PATCH_BYTES));
        assert!(read(&patch(&bomb)).unwrap_err().contains("inflate"));
    }
}
