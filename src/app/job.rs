//! Work that may take longer than a frame runs as a [`Task`] beside the UI, so dragging a slider
//! never waits for it: the lesson shows the last finished result and a progress bar with Cancel.
//! (A caller that expects a quick result may wait a bounded time for it: [`Job::poll_within`].)
//!
//! Two engines give the same behaviour (progress, cancel, one result):
//!
//! - **Native**: a thread runs the task's steps one after another, storing the fraction done
//!   and checking for a cancel between steps. Renders ([`Job::start_render`]) share one
//!   long-lived thread, one after another: the renderer makes its helper threads once per
//!   thread that renders, and a render superseded while it waited (a drag's) is skipped.
//! - **Browser** (wasm32, where a tab has no threads): [`Job::poll`], called by the lesson once
//!   per frame, runs steps and then asks for another frame. All the jobs polled in one frame
//!   share one [`SLICE_BUDGET`]: the first poll of a frame starts it, each poll runs steps while
//!   it lasts, and a poll that finds it spent runs none (its job waits for a later frame). Since
//!   every step is bounded, a frame's jobs take the budget plus one step at most, however many
//!   run (the Shading lesson has three previews and three readouts).
//!
//! A job runs only while it is wanted: a replaced or dropped job stops at its next step.
//!
//! A job whose work panics ends as [`Poll::Failed`] with the panic's message, natively: the
//! lesson says so in one line, keeps its last result and starts the same work again only when
//! its input changes. (In a browser a panic ends the page's program, as every panic there does:
//! wasm32 has no unwinding.)

use crate::work::Task;

/// How long the jobs polled in one frame may run steps in the browser before they yield it.
pub const SLICE_BUDGET: std::time::Duration = std::time::Duration::from_millis(8);

#[cfg(not(target_arch = "wasm32"))]
type Engine<T> = threaded::Threaded<T>;
#[cfg(target_arch = "wasm32")]
type Engine<T> = sliced::Sliced<T>;

/// Where a job stands when polled.
pub enum Poll<T> {
    /// Still running, this fraction done.
    Running(f32),
    /// Finished with this result; the job is spent.
    Done(T),
    /// Cancelled; the job is spent.
    Stopped,
    /// The work failed (it panicked) with this message; the job is spent.
    Failed(String),
}

/// A computation beside the UI producing one `T`.
pub struct Job<T> {
    engine: Engine<T>,
    /// What the job is doing, shown beside its progress bar.
    pub label: String,
}

impl<T: Send + 'static> Job<T> {
    /// Starts `task`; `ctx` is woken as it progresses and when it ends.
    pub fn start(
        ctx: &egui::Context,
        label: impl Into<String>,
        task: impl Task<Output = T> + Send + 'static,
    ) -> Job<T> {
        Job {
            engine: Engine::start(ctx, task),
            label: label.into(),
        }
    }

    /// [`Job::start`] for a render, which natively runs on the app's render thread.
    pub fn start_render(
        ctx: &egui::Context,
        label: impl Into<String>,
        task: impl Task<Output = T> + Send + 'static,
    ) -> Job<T> {
        #[cfg(not(target_arch = "wasm32"))]
        let engine = Engine::start_render(ctx, task);
        #[cfg(target_arch = "wasm32")]
        let engine = Engine::start(ctx, task);
        Job {
            engine,
            label: label.into(),
        }
    }

    /// Checks whether the job has finished; in the browser this is where its steps run.
    pub fn poll(&mut self) -> Poll<T> {
        self.engine.poll()
    }

    /// [`Job::poll`], waiting up to `wait` for the job to finish natively (in the browser the
    /// steps run on the UI's thread anyway, within the frame's budget).
    pub fn poll_within(&mut self, wait: std::time::Duration) -> Poll<T> {
        #[cfg(not(target_arch = "wasm32"))]
        return self.engine.poll_within(wait);
        #[cfg(target_arch = "wasm32")]
        {
            let _ = wait;
            self.engine.poll()
        }
    }

    /// The fraction done (0–1) last reported.
    pub fn fraction(&self) -> f32 {
        self.engine.fraction()
    }

    /// Stops the job at its next step; the next poll says [`Poll::Stopped`].
    pub fn cancel(&mut self) {
        self.engine.cancel();
    }
}

#[cfg(not(target_arch = "wasm32"))]
mod threaded {
    use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
    use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, TryRecvError};
    use std::sync::{Arc, OnceLock};
    use std::time::Duration;

    use super::Poll;
    use crate::work::{Task, run};

    /// The longest failure message a job gives, in characters: one line under a lesson.
    const MAX_FAILURE_CHARS: usize = 120;

    /// What the thread sends: the result, `None` when cancelled, or the panic's message.
    type Outcome<T> = Result<Option<T>, String>;

    /// The task's steps on a thread of their own.
    pub struct Threaded<T> {
        fraction: Arc<AtomicU32>,
        cancelled: Arc<AtomicBool>,
        result: Receiver<Outcome<T>>,
    }

    /// A job's whole life on a thread.
    type Work = Box<dyn FnOnce() + Send>;

    /// Where renders run, one after another: a thread kept for the app's life, started by the
    /// first render (`None` if it could not be).
    fn render_thread() -> Option<&'static Sender<Work>> {
        static THREAD: OnceLock<Option<Sender<Work>>> = OnceLock::new();
        THREAD
            .get_or_init(|| {
                let (sender, work) = mpsc::channel::<Work>();
                std::thread::Builder::new()
                    .name("rasterlab-render".to_owned())
                    .spawn(move || work.into_iter().for_each(|job| job()))
                    .ok()?;
                Some(sender)
            })
            .as_ref()
    }

    impl<T: Send + 'static> Threaded<T> {
        /// Starts `task` on a thread of its own.
        pub fn start(ctx: &egui::Context, task: impl Task<Output = T> + Send + 'static) -> Self {
            Self::begin(ctx, task, false)
        }

        /// Starts `task` on the render thread.
        pub fn start_render(
            ctx: &egui::Context,
            task: impl Task<Output = T> + Send + 'static,
        ) -> Self {
            Self::begin(ctx, task, true)
        }

        fn begin(
            ctx: &egui::Context,
            mut task: impl Task<Output = T> + Send + 'static,
            render: bool,
        ) -> Threaded<T> {
            let fraction = Arc::new(AtomicU32::new(0));
            let cancelled = Arc::new(AtomicBool::new(false));
            let (sender, result) = mpsc::channel();
            let (f, c, ctx) = (fraction.clone(), cancelled.clone(), ctx.clone());
            let work: Work = Box::new(move || {
                // Cancelled while it waited for the render thread: nothing to do.
                if c.load(Ordering::Relaxed) {
                    let _ = sender.send(Ok(None));
                    return;
                }
                // The task is dropped when this ends whatever happens, so unwinding out of it
                // leaves nothing half-changed behind for anyone to see.
                let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                    run(&mut task, |done| {
                        f.store(done.clamp(0.0, 1.0).to_bits(), Ordering::Relaxed);
                        ctx.request_repaint();
                        !c.load(Ordering::Relaxed)
                    })
                }))
                .map_err(|payload| panic_message(payload.as_ref()));
                // The receiver is gone only if the lesson dropped the job: nobody wants it.
                let _ = sender.send(outcome);
                ctx.request_repaint();
            });
            let work = match render.then(render_thread).flatten() {
                Some(thread) => thread.send(work).err().map(|unsent| unsent.0),
                None => Some(work),
            };
            if let Some(work) = work {
                // If no thread could be started, the sender is gone with the work and the
                // first poll says Stopped.
                let _ = std::thread::Builder::new()
                    .name("rasterlab-job".to_owned())
                    .spawn(work);
            }
            Threaded {
                fraction,
                cancelled,
                result,
            }
        }

        pub fn poll(&mut self) -> Poll<T> {
            match self.result.try_recv() {
                Ok(outcome) => finished(outcome),
                Err(TryRecvError::Disconnected) => Poll::Stopped,
                Err(TryRecvError::Empty) => Poll::Running(self.fraction()),
            }
        }

        pub fn poll_within(&mut self, wait: Duration) -> Poll<T> {
            match self.result.recv_timeout(wait) {
                Ok(outcome) => finished(outcome),
                Err(RecvTimeoutError::Disconnected) => Poll::Stopped,
                Err(RecvTimeoutError::Timeout) => Poll::Running(self.fraction()),
            }
        }

        pub fn fraction(&self) -> f32 {
            f32::from_bits(self.fraction.load(Ordering::Relaxed))
        }

        pub fn cancel(&mut self) {
            self.cancelled.store(true, Ordering::Relaxed);
        }
    }

    fn finished<T>(outcome: Outcome<T>) -> Poll<T> {
        match outcome {
            Ok(Some(value)) => Poll::Done(value),
            Ok(None) => Poll::Stopped,
            Err(message) => Poll::Failed(message),
        }
    }

    /// What a panic said, its first line and at most [`MAX_FAILURE_CHARS`] characters.
    fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
        let said = payload
            .downcast_ref::<&str>()
            .map(|s| (*s).to_owned())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "a panic without a message".to_owned());
        let first = said.lines().next().unwrap_or_default();
        let mut chars = first.chars();
        let head: String = chars.by_ref().take(MAX_FAILURE_CHARS).collect();
        if chars.next().is_some() {
            format!("{head}…")
        } else {
            head
        }
    }

    impl<T> Drop for Threaded<T> {
        /// A replaced or abandoned job stops working instead of finishing for nobody.
        fn drop(&mut self) {
            self.cancelled.store(true, Ordering::Relaxed);
        }
    }
}

/// Built natively for its tests: the engine is plain Rust.
#[cfg(any(target_arch = "wasm32", test))]
mod sliced {
    use std::cell::Cell;

    use web_time::Instant;

    use super::{Poll, SLICE_BUDGET};
    use crate::work::{Step, Task, run_until};

    thread_local! {
        /// The frame (egui's pass number) whose budget is being spent, and when it ends.
        static FRAME: Cell<Option<(u64, Instant)>> = const { Cell::new(None) };
    }

    /// When the current frame's budget for steps ends; `None` once it has. The first poll of a
    /// frame starts the budget.
    fn frame_deadline(ctx: &egui::Context) -> Option<Instant> {
        let pass = ctx.cumulative_pass_nr();
        let now = Instant::now();
        let deadline = FRAME.with(|frame| match frame.get() {
            Some((p, deadline)) if p == pass => deadline,
            _ => {
                let deadline = now + SLICE_BUDGET;
                frame.set(Some((pass, deadline)));
                deadline
            }
        });
        (now < deadline).then_some(deadline)
    }

    /// The task's steps, run from the UI's frames.
    pub struct Sliced<T> {
        /// `None` once finished or cancelled.
        task: Option<Box<dyn Task<Output = T>>>,
        fraction: f32,
        ctx: egui::Context,
    }

    impl<T: 'static> Sliced<T> {
        pub fn start(ctx: &egui::Context, task: impl Task<Output = T> + 'static) -> Sliced<T> {
            // The first steps run in the next frame's poll.
            ctx.request_repaint();
            Sliced {
                task: Some(Box::new(task)),
                fraction: 0.0,
                ctx: ctx.clone(),
            }
        }

        pub fn poll(&mut self) -> Poll<T> {
            let Some(task) = &mut self.task else {
                return Poll::Stopped;
            };
            let Some(deadline) = frame_deadline(&self.ctx) else {
                // The frame's budget went to jobs polled before this one.
                self.ctx.request_repaint();
                return Poll::Running(self.fraction);
            };
            match run_until(task.as_mut(), || Instant::now() >= deadline) {
                Step::Pending(fraction) => {
                    self.fraction = fraction.clamp(0.0, 1.0);
                    self.ctx.request_repaint();
                    Poll::Running(self.fraction)
                }
                Step::Done(value) => {
                    self.task = None;
                    Poll::Done(value)
                }
            }
        }

        pub fn fraction(&self) -> f32 {
            self.fraction
        }

        pub fn cancel(&mut self) {
            self.task = None;
        }
    }
}

/// The progress bar and Cancel button of a running job; returns true when Cancel was clicked.
pub fn progress_ui(ui: &mut egui::Ui, label: &str, fraction: f32) -> bool {
    let mut cancel = false;
    ui.horizontal(|ui| {
        ui.add(
            egui::ProgressBar::new(fraction)
                .desired_width(180.0)
                .show_percentage(),
        );
        ui.label(label);
        cancel = ui.button("Cancel").clicked();
    });
    cancel
}

#[cfg(test)]
mod tests {
    use std::sync::mpsc;
    use std::time::Duration;

    use web_time::Instant;

    use super::sliced::Sliced;
    use super::*;
    use crate::work::tests::Squares;
    use crate::work::{Step, once};

    /// Ends the frame: the next poll starts a new frame's budget.
    fn next_frame(ctx: &egui::Context) {
        ctx.run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
    }

    fn wait<T: Send + 'static>(job: &mut Job<T>) -> Poll<T> {
        loop {
            match job.poll() {
                Poll::Running(_) => std::thread::sleep(Duration::from_millis(1)),
                other => return other,
            }
        }
    }

    #[test]
    fn a_job_delivers_its_result() {
        let ctx = egui::Context::default();
        let mut job = Job::start(&ctx, "sum", Squares::new(1000, 7));
        assert!(matches!(wait(&mut job), Poll::Done(332_833_500)));
        // Spent once its thread has ended, which may be a moment after it reported.
        assert!(matches!(wait(&mut job), Poll::Stopped), "a job is spent");
    }

    /// Waits on a gate in its first step, then counts forever.
    struct Gated(mpsc::Receiver<()>);

    impl Task for Gated {
        type Output = ();
        fn step(&mut self) -> Step<()> {
            let _ = self.0.recv();
            Step::Pending(0.5)
        }
    }

    #[test]
    fn a_cancelled_job_stops() {
        let ctx = egui::Context::default();
        let (go, gate) = mpsc::channel::<()>();
        let mut job = Job::start(&ctx, "loop", Gated(gate));
        job.cancel();
        let _ = go.send(());
        assert!(matches!(wait(&mut job), Poll::Stopped));
    }

    /// The name of the thread a step runs on.
    fn thread_name() -> Option<String> {
        std::thread::current().name().map(str::to_owned)
    }

    #[test]
    fn renders_share_one_thread_and_one_cancelled_while_waiting_never_runs() {
        let ctx = egui::Context::default();
        let (started, busy) = mpsc::channel::<()>();
        let (go, gate) = mpsc::channel::<()>();
        let mut first = Job::start_render(
            &ctx,
            "first",
            once(move || {
                let _ = started.send(());
                let _ = gate.recv();
                thread_name()
            }),
        );
        busy.recv().unwrap();
        let ran = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let r = ran.clone();
        let mut superseded = Job::start_render(
            &ctx,
            "superseded",
            once(move || r.store(true, std::sync::atomic::Ordering::Relaxed)),
        );
        superseded.cancel();
        let mut third = Job::start_render(&ctx, "third", once(thread_name));
        go.send(()).unwrap();
        let render = Some("rasterlab-render".to_owned());
        assert!(matches!(wait(&mut first), Poll::Done(name) if name == render));
        assert!(matches!(wait(&mut superseded), Poll::Stopped));
        assert!(matches!(wait(&mut third), Poll::Done(name) if name == render));
        assert!(
            !ran.load(std::sync::atomic::Ordering::Relaxed),
            "a cancelled render waiting for the thread runs no step"
        );
    }

    /// Panics in its first step.
    struct Panicking;

    impl Task for Panicking {
        type Output = ();
        fn step(&mut self) -> Step<()> {
            panic!("index out of bounds: the len is 3 but the index is 7")
        }
    }

    #[test]
    fn a_job_that_panics_fails_with_the_panics_message() {
        let ctx = egui::Context::default();
        let mut job = Job::start(&ctx, "doomed", Panicking);
        match wait(&mut job) {
            Poll::Failed(message) => {
                assert_eq!(
                    message,
                    "index out of bounds: the len is 3 but the index is 7"
                )
            }
            _ => panic!("a panic is a failure, not a cancel"),
        }
        // Spent once its thread has ended, which may be a moment after it reported.
        assert!(matches!(wait(&mut job), Poll::Stopped), "a job is spent");
    }

    /// A step of about a millisecond.
    struct Slow(u32);

    impl Task for Slow {
        type Output = u32;
        fn step(&mut self) -> Step<u32> {
            std::thread::sleep(Duration::from_millis(1));
            self.0 -= 1;
            if self.0 == 0 {
                Step::Done(7)
            } else {
                Step::Pending(1.0 / f32::from(u16::try_from(self.0).unwrap_or(u16::MAX)))
            }
        }
    }

    #[test]
    fn a_sliced_poll_yields_the_frame_after_its_budget() {
        let ctx = egui::Context::default();
        let mut job = Sliced::start(&ctx, Slow(200));
        let mut polls = 0;
        let mut last = 0.0;
        let result = loop {
            next_frame(&ctx);
            let start = Instant::now();
            let poll = job.poll();
            // The budget plus one step, with room for a busy machine.
            assert!(start.elapsed() < SLICE_BUDGET + Duration::from_millis(40));
            polls += 1;
            match poll {
                Poll::Running(f) => {
                    assert!(f >= last, "progress went from {last} back to {f}");
                    assert_eq!(job.fraction(), f);
                    last = f;
                }
                Poll::Done(v) => break v,
                Poll::Stopped | Poll::Failed(_) => panic!("stopped without a cancel"),
            }
        };
        assert_eq!(result, 7);
        assert!(polls > 1, "200 ms of work took {polls} polls");
        assert!(matches!(job.poll(), Poll::Stopped), "a job is spent");
    }

    #[test]
    fn a_sliced_job_gives_the_threaded_result_and_stops_when_cancelled() {
        let ctx = egui::Context::default();
        let mut sliced = Sliced::start(&ctx, Squares::new(100_000, 10));
        let from_slices = loop {
            next_frame(&ctx);
            match sliced.poll() {
                Poll::Running(_) => {}
                Poll::Done(v) => break Some(v),
                Poll::Stopped | Poll::Failed(_) => break None,
            }
        };
        let mut threaded = Job::start(&ctx, "sum", Squares::new(100_000, 10));
        let from_thread = match wait(&mut threaded) {
            Poll::Done(v) => Some(v),
            _ => None,
        };
        assert_eq!(from_slices, from_thread);
        assert!(from_slices.is_some());

        let mut cancelled = Sliced::start(&ctx, Slow(1000));
        next_frame(&ctx);
        assert!(matches!(cancelled.poll(), Poll::Running(_)));
        cancelled.cancel();
        assert!(matches!(cancelled.poll(), Poll::Stopped));
        let mut one = Sliced::start(&ctx, once(|| "done"));
        next_frame(&ctx);
        assert!(matches!(one.poll(), Poll::Done("done")));
    }

    #[test]
    fn the_jobs_of_one_frame_share_its_budget() {
        let ctx = egui::Context::default();
        let mut first = Sliced::start(&ctx, Slow(1000));
        let mut second = Sliced::start(&ctx, Slow(1000));
        next_frame(&ctx);
        let start = Instant::now();
        assert!(matches!(first.poll(), Poll::Running(_)));
        assert!(matches!(second.poll(), Poll::Running(_)));
        // The first job spent the budget; the second ran no step and has done nothing.
        assert!(first.fraction() > 0.0);
        assert_eq!(second.fraction(), 0.0);
        assert!(start.elapsed() < SLICE_BUDGET + Duration::from_millis(40));
        // The next frame has a budget of its own.
        next_frame(&ctx);
        assert!(matches!(second.poll(), Poll::Running(_)));
        assert!(second.fraction() > 0.0);
    }
}
