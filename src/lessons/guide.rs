//! The first page's text: what each lesson teaches and what to try in it, read from the
//! lesson's page in docs/lessons (compiled in), so that the app and the docs say the same.

use std::sync::OnceLock;

use crate::lessons::registry::LessonId;

/// Each lesson's summary and things to try, read from its page once.
fn read() -> &'static [(String, Vec<String>)] {
    static GUIDE: OnceLock<Vec<(String, Vec<String>)>> = OnceLock::new();
    GUIDE.get_or_init(|| {
        LessonId::ALL
            .into_iter()
            .map(|lesson| (read_summary(lesson), read_things_to_try(lesson)))
            .collect()
    })
}

/// The opening of the page's "What it teaches", as plain text: its first sentences, at
/// least 80 characters of them.
pub fn summary(lesson: LessonId) -> &'static str {
    &read()[lesson.position()].0
}

/// The page's "Things to try", one plain-text item per bullet.
pub fn things_to_try(lesson: LessonId) -> &'static [String] {
    &read()[lesson.position()].1
}

/// The lesson's page in docs/lessons.
pub fn page(lesson: LessonId) -> &'static str {
    lesson.info().page
}

fn read_summary(lesson: LessonId) -> String {
    let text = section(page(lesson), "What it teaches").unwrap_or_default();
    let paragraph = text.trim().split("\n\n").next().unwrap_or_default();
    let flat = plain(&paragraph.split_whitespace().collect::<Vec<_>>().join(" "));
    // A paragraph that leads into a formula ends with a colon.
    let flat = match flat.strip_suffix(':') {
        Some(lead) => format!("{lead}."),
        None => flat,
    };
    let mut end = 0;
    while end < 80 {
        match flat[end..].find(". ") {
            Some(i) => end += i + 1,
            None if end > 0 => break,
            None => return flat,
        }
    }
    flat[..end].to_owned()
}

fn read_things_to_try(lesson: LessonId) -> Vec<String> {
    let text = section(page(lesson), "Things to try").unwrap_or_default();
    let mut items: Vec<String> = Vec::new();
    for line in text.lines() {
        if let Some(first) = line.strip_prefix("- ") {
            items.push(first.trim().to_owned());
        } else if let Some(last) = items.last_mut()
            && !line.trim().is_empty()
        {
            last.push(' ');
            last.push_str(line.trim());
        }
    }
    items.iter().map(|item| plain(item)).collect()
}

/// The body of the `## heading` section of `markdown`, up to the next `## `.
fn section<'a>(markdown: &'a str, heading: &str) -> Option<&'a str> {
    let start = markdown.find(&format!("\n## {heading}\n"))? + heading.len() + 5;
    let rest = &markdown[start..];
    Some(rest.find("\n## ").map_or(rest, |end| &rest[..end]))
}

/// Markdown emphasis and code marks removed.
fn plain(text: &str) -> String {
    text.replace("**", "").replace(['*', '`'], "")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_lesson_has_a_summary_and_things_to_try() {
        for lesson in LessonId::ALL {
            let summary = summary(lesson);
            assert!(summary.len() > 30 && summary.ends_with('.'), "{summary}");
            let items = things_to_try(lesson);
            assert!(items.len() >= 3, "{}: {items:?}", lesson.title());
            for item in items {
                assert!(!item.contains("**") && !item.contains('`'), "{item}");
                assert!(!item.contains("\n"), "{item}");
            }
        }
        assert!(things_to_try(LessonId::Lines)[0].starts_with("Figure 1 case: press →"));
    }
}
