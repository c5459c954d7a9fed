//! Undo and redo by snapshots: small lesson states are cheap to copy, and a snapshot restores
//! exactly, where replaying inverse edits could drift.

/// Past and future snapshots of a lesson, with the setup last committed.
#[derive(Clone, Debug)]
pub struct History<T> {
    past: Vec<T>,
    future: Vec<T>,
    committed: T,
}

/// How many edits undo remembers.
const DEPTH: usize = 200;

impl<T: Clone + PartialEq> History<T> {
    /// Starts with `state` as the committed state and nothing to undo.
    pub fn new(state: T) -> Self {
        History {
            past: Vec::new(),
            future: Vec::new(),
            committed: state,
        }
    }

    /// Records `state` as a new edit if it differs from the committed one; call when no drag or
    /// text edit is in progress, so one gesture makes one undo step.
    pub fn commit(&mut self, state: &T) {
        if *state != self.committed {
            let previous = std::mem::replace(&mut self.committed, state.clone());
            self.past.push(previous);
            if self.past.len() > DEPTH {
                self.past.remove(0);
            }
            self.future.clear();
        }
    }

    /// Commits `state` at the end of a frame unless a drag or a text edit is still under way.
    pub fn commit_finished(&mut self, ctx: &egui::Context, state: &T) {
        if !(ctx.egui_is_using_pointer() || ctx.egui_wants_keyboard_input()) {
            self.commit(state);
        }
    }

    /// Replaces `state` with `new` as one edit (opening a link): any edit still pending is
    /// committed first, so one undo returns to `state` exactly as it was.
    pub fn replace(&mut self, state: &mut T, new: T) {
        self.commit(state);
        *state = new;
        self.commit(state);
    }

    /// The state before the last edit, if any; `current` becomes redoable.
    pub fn undo(&mut self, current: &T) -> Option<T> {
        let previous = self.past.pop()?;
        self.future.push(current.clone());
        self.committed = previous.clone();
        Some(previous)
    }

    /// The state undone last, if any.
    pub fn redo(&mut self, current: &T) -> Option<T> {
        let next = self.future.pop()?;
        self.past.push(current.clone());
        self.committed = next.clone();
        Some(next)
    }

    /// Replaces `state` with the state before the last edit; false when there is none.
    pub fn undo_into(&mut self, state: &mut T) -> bool {
        self.undo(state).map(|previous| *state = previous).is_some()
    }

    /// Replaces `state` with the state undone last; false when there is none.
    pub fn redo_into(&mut self, state: &mut T) -> bool {
        self.redo(state).map(|next| *state = next).is_some()
    }

    /// Whether there is anything to undo.
    pub fn can_undo(&self) -> bool {
        !self.past.is_empty()
    }

    /// Whether there is anything to redo.
    pub fn can_redo(&self) -> bool {
        !self.future.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undo_then_redo_restores_each_state() {
        let mut h = History::new(0);
        h.commit(&1);
        h.commit(&1);
        h.commit(&2);
        assert_eq!(h.undo(&2), Some(1));
        assert_eq!(h.undo(&1), Some(0));
        assert_eq!(h.undo(&0), None);
        assert_eq!(h.redo(&0), Some(1));
        h.commit(&5);
        assert!(!h.can_redo(), "a new edit drops the redo branch");
    }

    #[test]
    fn a_replacement_is_one_undo_step_after_the_pending_edit() {
        let mut h = History::new(0);
        let mut state = 1;
        h.replace(&mut state, 9);
        assert_eq!(state, 9);
        assert_eq!(h.undo(&9), Some(1), "the pending edit is kept");
        assert_eq!(h.undo(&1), Some(0));
    }
}
