//! Work in bounded steps. A long computation (a measurement, a halftoning, a render) is a
//! [`Task`]: each call of [`Task::step`] does a small, bounded piece (a band of rows, one
//! variant, a batch of rotations) and says how far along it is, and the last step yields the
//! result. The same task can then run to the end in one go ([`run`], on a thread or in the CLI)
//! or a few milliseconds at a time between the frames of a UI that has no threads (a browser
//! tab), with [`run_until`].
//!
//! **Invariant.** Slicing never changes the result: a task's output depends only on its input,
//! never on how many steps ran in one call, and the fraction it reports never decreases.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Where a task stands after a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Step<T> {
    /// More to do; this fraction (0–1) is done.
    Pending(f32),
    /// Finished with this result.
    Done(T),
}

/// A computation that advances in bounded steps. After [`Step::Done`], `step` is not called
/// again.
pub trait Task {
    /// What the finished task yields.
    type Output;

    /// Does the next piece of work: a few milliseconds at most, so that a frame can afford one.
    fn step(&mut self) -> Step<Self::Output>;

    /// Whether the task is waiting for something outside it (a browser decoding a picture
    /// off the page's thread), so that stepping it again now would only spin: [`run_until`]
    /// then returns to let the frame go.
    fn waiting(&self) -> bool {
        false
    }
}

/// Runs `task` to the end, calling `keep_going` with the fraction done after every pending step;
/// `None` as soon as it returns `false` (no further step runs).
pub fn run<T>(
    task: &mut (impl Task<Output = T> + ?Sized),
    mut keep_going: impl FnMut(f32) -> bool,
) -> Option<T> {
    loop {
        match task.step() {
            Step::Done(value) => return Some(value),
            Step::Pending(fraction) => {
                if !keep_going(fraction) {
                    return None;
                }
            }
        }
    }
}

/// Runs at least one step of `task`, and more while `spent()` is false (a frame's time budget,
/// or a count in tests) and the task is not [`Task::waiting`]; returns where the last step
/// left it.
pub fn run_until<T>(
    task: &mut (impl Task<Output = T> + ?Sized),
    mut spent: impl FnMut() -> bool,
) -> Step<T> {
    loop {
        match task.step() {
            Step::Pending(_) if !task.waiting() && !spent() => {}
            other => return other,
        }
    }
}

/// A task of one step: for work that cannot be split and is small enough for one frame.
pub struct Once<F>(Option<F>);

/// Wraps `work` as a one-step [`Task`].
pub fn once<T, F: FnOnce() -> T>(work: F) -> Once<F> {
    Once(Some(work))
}

impl<T, F: FnOnce() -> T> Task for Once<F> {
    type Output = T;

    fn step(&mut self) -> Step<T> {
        match self.0.take() {
            Some(work) => Step::Done(work()),
            // A finished task is not stepped again (see [`Task`]); if it were, it stays done
            // with nothing more to give.
            None => Step::Pending(1.0),
        }
    }
}

/// `task` with `f` applied to its result.
pub fn map<T: Task, U, F: FnMut(T::Output) -> U>(task: T, f: F) -> Map<T, F> {
    Map { task, f }
}

/// A task whose result is mapped (see [`map`]).
pub struct Map<T, F> {
    task: T,
    f: F,
}

impl<T: Task, U, F: FnMut(T::Output) -> U> Task for Map<T, F> {
    type Output = U;

    fn step(&mut self) -> Step<U> {
        match self.task.step() {
            Step::Pending(f) => Step::Pending(f),
            Step::Done(value) => Step::Done((self.f)(value)),
        }
    }

    fn waiting(&self) -> bool {
        self.task.waiting()
    }
}

/// `task`, waiting before its first step for as long as `hold` is set: a test can keep a job
/// running across as many frames as it likes, however fast the machine, then let it go. Once
/// the task has begun, the hold no longer matters (the fraction done never goes back).
pub fn held<T: Task>(task: T, hold: Arc<AtomicBool>) -> Held<T> {
    Held {
        task,
        hold,
        begun: false,
    }
}

/// A task that waits to begin (see [`held`]).
pub struct Held<T> {
    task: T,
    hold: Arc<AtomicBool>,
    begun: bool,
}

impl<T: Task> Task for Held<T> {
    type Output = T::Output;

    fn step(&mut self) -> Step<T::Output> {
        if !self.begun && self.hold.load(Ordering::Acquire) {
            // On a thread, a nap rather than a spin; in a browser, `waiting` lets the frame go.
            #[cfg(not(target_arch = "wasm32"))]
            std::thread::sleep(std::time::Duration::from_millis(1));
            return Step::Pending(0.0);
        }
        self.begun = true;
        self.task.step()
    }

    fn waiting(&self) -> bool {
        (!self.begun && self.hold.load(Ordering::Acquire)) || self.task.waiting()
    }
}

/// Runs `first` and then `second`, yielding both results; each is half of the fraction done.
pub fn pair<A: Task, B: Task>(first: A, second: B) -> Pair<A, B> {
    Pair {
        first,
        second,
        first_output: None,
    }
}

/// Two tasks one after the other (see [`pair`]).
pub struct Pair<A: Task, B> {
    first: A,
    second: B,
    first_output: Option<A::Output>,
}

impl<A: Task, B: Task> Task for Pair<A, B> {
    type Output = (A::Output, B::Output);

    fn step(&mut self) -> Step<Self::Output> {
        if self.first_output.is_none() {
            return match self.first.step() {
                Step::Pending(f) => Step::Pending(0.5 * f),
                Step::Done(a) => {
                    self.first_output = Some(a);
                    Step::Pending(0.5)
                }
            };
        }
        match self.second.step() {
            Step::Pending(f) => Step::Pending(0.5 + 0.5 * f),
            Step::Done(b) => match self.first_output.take() {
                Some(a) => Step::Done((a, b)),
                // Not reached: the branch above filled it before the second task began.
                None => Step::Pending(1.0),
            },
        }
    }

    fn waiting(&self) -> bool {
        if self.first_output.is_none() {
            self.first.waiting()
        } else {
            self.second.waiting()
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use proptest::prelude::*;

    use super::*;

    /// Sums the squares of `0..n`, `chunk` numbers per step, and counts its steps.
    pub(crate) struct Squares {
        pub n: u64,
        pub chunk: u64,
        pub next: u64,
        pub sum: u64,
        pub steps: usize,
    }

    impl Squares {
        pub(crate) fn new(n: u64, chunk: u64) -> Squares {
            Squares {
                n,
                chunk: chunk.max(1),
                next: 0,
                sum: 0,
                steps: 0,
            }
        }
    }

    impl Task for Squares {
        type Output = u64;

        fn step(&mut self) -> Step<u64> {
            self.steps += 1;
            let end = (self.next + self.chunk).min(self.n);
            self.sum += (self.next..end).map(|i| i * i).sum::<u64>();
            self.next = end;
            if self.next == self.n {
                Step::Done(self.sum)
            } else {
                Step::Pending(self.next as f32 / self.n as f32)
            }
        }
    }

    #[test]
    fn a_task_runs_to_its_result() {
        let mut task = Squares::new(10, 3);
        assert_eq!(run(&mut task, |_| true), Some(285));
        assert_eq!(task.steps, 4);
        assert_eq!(run(&mut once(|| 2 + 2), |_| false), Some(4));
        let both = run(&mut pair(Squares::new(10, 3), Squares::new(4, 1)), |_| true);
        assert_eq!(both, Some((285, 14)));
        let doubled = run(&mut map(Squares::new(10, 3), |s| 2 * s), |_| true);
        assert_eq!(doubled, Some(570));
    }

    #[test]
    fn a_held_task_begins_only_when_let_go_and_is_not_held_again() {
        let hold = Arc::new(AtomicBool::new(true));
        let mut task = held(Squares::new(10, 3), hold.clone());
        for _ in 0..3 {
            assert_eq!(task.step(), Step::Pending(0.0));
            assert!(task.waiting(), "a held task lets a browser's frame go");
        }
        assert_eq!(task.task.steps, 0, "nothing ran while held");
        hold.store(false, Ordering::Release);
        assert_eq!(task.step(), Step::Pending(0.3));
        hold.store(true, Ordering::Release);
        assert!(!task.waiting());
        assert_eq!(run(&mut task, |_| true), Some(285));
    }

    #[test]
    fn a_refused_step_ends_the_run() {
        let mut task = Squares::new(100, 10);
        let mut seen = 0;
        let stopped = run(&mut task, |_| {
            seen += 1;
            seen < 3
        });
        assert_eq!(stopped, None);
        assert_eq!(task.steps, 3, "no step runs after the refusal");
    }

    proptest! {
        #[test]
        fn slicing_never_changes_the_result(
            n in 1u64..500,
            chunk in 1u64..50,
            slices in prop::collection::vec(1usize..8, 1..200),
        ) {
            let whole = run(&mut Squares::new(n, chunk), |_| true);
            let mut task = Squares::new(n, chunk);
            let mut last = 0.0f32;
            let mut sliced = None;
            for &budget in slices.iter().cycle() {
                let mut left = budget;
                let step = run_until(&mut task, || {
                    left -= 1;
                    left == 0
                });
                match step {
                    Step::Pending(f) => {
                        prop_assert!(f >= last && f <= 1.0, "progress {last} then {f}");
                        last = f;
                    }
                    Step::Done(v) => {
                        sliced = Some(v);
                        break;
                    }
                }
            }
            prop_assert_eq!(sliced, whole);
        }
    }
}
