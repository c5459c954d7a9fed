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
//! - **Browser** (wasm32, where a tab has no threads): the running jobs take turns in ticks,
//!   each a task of its own on the page's thread between its frames and input events. A tick
//!   runs steps for one [`SLICE_BUDGET`] and asks for the next at once, so the work gets what
//!   the frames leave of the thread; a job asks for a frame only to show its progress (ten a
//!   second) and its result. Since every step is bounded, input waits for the budget plus one
//!   step at most, however many jobs run (the Shading lesson has three previews and three
//!   readouts). [`Job::poll`] only reads where the job stands.
//!
//! A job runs only while it is wanted: a replaced or dropped job stops at its next step.
//!
//! A job whose work panics ends as [`Poll::Failed`] with the panic's message, natively: the
//! lesson says so in one line, keeps its last result and starts the same work again only when
//! its input changes. (In a browser a panic ends the page's program, as every panic there does:
//! wasm32 has no unwinding.)

use crate::work::Task;

/// How long one tick of the browser's jobs runs steps before it yields the page's thread.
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

    /// Checks whether the job has finished.
    pub fn poll(&mut self) -> Poll<T> {
        self.engine.poll()
    }

    /// [`Job::poll`], waiting up to `wait` for the job to finish natively (in the browser the
    /// steps run on the UI's thread, between frames, and waiting would only stop them).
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

/// Built natively for its tests: the engine is plain Rust; only the browser's wake-up is not.
#[cfg(any(target_arch = "wasm32", test))]
mod sliced {
    use std::cell::{Cell, RefCell};
    use std::collections::VecDeque;
    use std::rc::Rc;
    use std::time::Duration;

    use web_time::Instant;

    use super::{Poll, SLICE_BUDGET};
    use crate::work::{Step, Task, run_until};

    /// How often a running job asks for a frame to show its progress. Every frame draws the
    /// whole UI on the tab's one thread: time the work does not get.
    const PROGRESS_FRAMES: Duration = Duration::from_millis(100);

    /// How long the queue rests when every job waits for the browser (a picture decoding),
    /// instead of asking again at once and spinning.
    const WAITING_REST_MS: i32 = 10;

    /// Where a job stands after a slice of its steps.
    #[derive(Clone, Copy, PartialEq, Eq)]
    enum After {
        /// It has steps to run now.
        Busy,
        /// It waits for something outside it.
        Waiting,
        /// It finished, or was cancelled or dropped: it leaves the queue.
        Finished,
    }

    /// What the queue runs: a job's steps until `deadline`.
    trait Slice {
        fn run_until(&mut self, deadline: Instant) -> After;
    }

    /// A job's state, shared by the job and the queue.
    struct Shared<T> {
        /// `None` once finished or cancelled.
        task: Option<Box<dyn Task<Output = T>>>,
        fraction: f32,
        result: Option<T>,
        ctx: egui::Context,
        /// When progress last asked for a frame.
        shown: Instant,
    }

    impl<T> Slice for Shared<T> {
        fn run_until(&mut self, deadline: Instant) -> After {
            let Some(task) = &mut self.task else {
                return After::Finished;
            };
            match run_until(task.as_mut(), || Instant::now() >= deadline) {
                Step::Pending(fraction) => {
                    self.fraction = fraction.clamp(0.0, 1.0);
                    if self.shown.elapsed() >= PROGRESS_FRAMES {
                        self.shown = Instant::now();
                        self.ctx.request_repaint();
                    }
                    if task.waiting() {
                        After::Waiting
                    } else {
                        After::Busy
                    }
                }
                Step::Done(value) => {
                    self.task = None;
                    self.result = Some(value);
                    self.ctx.request_repaint();
                    After::Finished
                }
            }
        }
    }

    thread_local! {
        /// The running jobs, in the order of their turns.
        static QUEUE: RefCell<VecDeque<Rc<RefCell<dyn Slice>>>> = RefCell::new(VecDeque::new());
        /// Whether a tick is already on its way.
        static WOKEN: Cell<bool> = const { Cell::new(false) };
    }

    /// Runs the queued jobs' steps for one [`SLICE_BUDGET`], each in its turn from where the
    /// last tick stopped, and asks for another tick while any has work left. In the browser
    /// each tick is a task of its own between the page's frames and input, so the work gets
    /// what the frames leave of the thread, not a share of every frame.
    pub fn tick() {
        WOKEN.set(false);
        let deadline = Instant::now() + SLICE_BUDGET;
        let mut turns = QUEUE.with(|q| q.borrow().len());
        let mut busy = false;
        while turns > 0 && Instant::now() < deadline {
            turns -= 1;
            let Some(job) = QUEUE.with(|q| q.borrow_mut().pop_front()) else {
                break;
            };
            let after = job.borrow_mut().run_until(deadline);
            busy |= after == After::Busy;
            if after != After::Finished {
                QUEUE.with(|q| q.borrow_mut().push_back(job));
            }
        }
        // Jobs the deadline left without a turn are busy as far as anyone knows.
        busy |= turns > 0;
        if QUEUE.with(|q| !q.borrow().is_empty()) {
            wake(if busy { 0 } else { WAITING_REST_MS });
        }
    }

    /// Asks for a [`tick`] after `rest_ms`, unless one is already coming.
    fn wake(rest_ms: i32) {
        if !WOKEN.replace(true) {
            post(rest_ms);
        }
    }

    /// Runs [`tick`] as a task of its own: at once through a message port (a timer nested
    /// in timers waits at least 4 ms), after a rest through a timer.
    #[cfg(target_arch = "wasm32")]
    fn post(rest_ms: i32) {
        use wasm_bindgen::JsCast;
        use wasm_bindgen::closure::Closure;
        thread_local! {
            static PORT: Option<web_sys::MessagePort> = {
                let channel = web_sys::MessageChannel::new().ok()?;
                let handler = Closure::<dyn FnMut()>::new(tick);
                channel.port1().set_onmessage(Some(handler.as_ref().unchecked_ref()));
                // The handler lives as long as the page.
                handler.forget();
                Some(channel.port2())
            };
        }
        let posted = rest_ms == 0
            && PORT.with(|port| {
                port.as_ref()
                    .is_some_and(|p| p.post_message(&wasm_bindgen::JsValue::NULL).is_ok())
            });
        if !posted && let Some(window) = web_sys::window() {
            let handler = Closure::once_into_js(tick);
            let _ = window.set_timeout_with_callback_and_timeout_and_arguments_0(
                handler.unchecked_ref(),
                rest_ms,
            );
        }
    }

    /// Natively (the engine's tests) nothing wakes the queue: the tests call [`tick`].
    #[cfg(not(target_arch = "wasm32"))]
    fn post(_rest_ms: i32) {}

    /// How many jobs the queue holds.
    #[cfg(test)]
    pub fn queued() -> usize {
        QUEUE.with(|q| q.borrow().len())
    }

    /// The task's steps, run by [`tick`] between the page's frames.
    pub struct Sliced<T> {
        shared: Rc<RefCell<Shared<T>>>,
    }

    impl<T: 'static> Sliced<T> {
        pub fn start(ctx: &egui::Context, task: impl Task<Output = T> + 'static) -> Sliced<T> {
            let shared = Rc::new(RefCell::new(Shared {
                task: Some(Box::new(task)),
                fraction: 0.0,
                result: None,
                ctx: ctx.clone(),
                shown: Instant::now(),
            }));
            let slice: Rc<RefCell<dyn Slice>> = shared.clone();
            QUEUE.with(|q| q.borrow_mut().push_back(slice));
            wake(0);
            Sliced { shared }
        }

        pub fn poll(&mut self) -> Poll<T> {
            let mut shared = self.shared.borrow_mut();
            if let Some(value) = shared.result.take() {
                Poll::Done(value)
            } else if shared.task.is_none() {
                Poll::Stopped
            } else {
                Poll::Running(shared.fraction)
            }
        }

        pub fn fraction(&self) -> f32 {
            self.shared.borrow().fraction
        }

        pub fn cancel(&mut self) {
            self.shared.borrow_mut().task = None;
        }
    }

    impl<T> Drop for Sliced<T> {
        /// A replaced or abandoned job leaves the queue at its next turn.
        fn drop(&mut self) {
            self.shared.borrow_mut().task = None;
        }
    }
}

/// The progress bar and Cancel button of a running job; returns true when Cancel was clicked.
pub fn progress_ui(ui: &mut egui::Ui, label: &str, fraction: f32) -> bool {
    let mut cancel = false;
    // Wrapped: in a narrow panel the label and Cancel go on to the next line instead of past
    // the panel's edge, where Cancel could not be seen.
    ui.horizontal_wrapped(|ui| {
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
    fn a_tick_yields_the_thread_after_its_budget() {
        let ctx = egui::Context::default();
        let mut job = Sliced::start(&ctx, Slow(200));
        let mut ticks = 0;
        let mut last = 0.0;
        let result = loop {
            let start = Instant::now();
            sliced::tick();
            // The budget plus one step, with room for a busy machine.
            assert!(start.elapsed() < SLICE_BUDGET + Duration::from_millis(40));
            ticks += 1;
            match job.poll() {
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
        assert!(ticks > 1, "200 ms of work took {ticks} ticks");
        assert!(matches!(job.poll(), Poll::Stopped), "a job is spent");
        assert_eq!(sliced::queued(), 0, "a finished job leaves the queue");
    }

    #[test]
    fn a_sliced_job_gives_the_threaded_result_and_stops_when_cancelled_or_dropped() {
        let ctx = egui::Context::default();
        let mut sliced = Sliced::start(&ctx, Squares::new(100_000, 10));
        let from_slices = loop {
            sliced::tick();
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
        sliced::tick();
        assert!(matches!(cancelled.poll(), Poll::Running(_)));
        cancelled.cancel();
        assert!(matches!(cancelled.poll(), Poll::Stopped));
        let dropped = Sliced::start(&ctx, Slow(1000));
        drop(dropped);
        let mut one = Sliced::start(&ctx, once(|| "done"));
        sliced::tick();
        assert!(matches!(one.poll(), Poll::Done("done")));
        assert_eq!(
            sliced::queued(),
            0,
            "cancelled and dropped jobs leave the queue"
        );
    }

    #[test]
    fn the_jobs_of_one_tick_share_its_budget_and_take_turns() {
        let ctx = egui::Context::default();
        let first = Sliced::start(&ctx, Slow(1000));
        let second = Sliced::start(&ctx, Slow(1000));
        let start = Instant::now();
        sliced::tick();
        // The first job spent the budget; the second ran no step and has done nothing.
        assert!(first.fraction() > 0.0);
        assert_eq!(second.fraction(), 0.0);
        assert!(start.elapsed() < SLICE_BUDGET + Duration::from_millis(40));
        // The next tick begins with the second.
        let done = first.fraction();
        sliced::tick();
        assert!(second.fraction() > 0.0);
        assert_eq!(first.fraction(), done);
    }

    /// Waits for something outside it until `ready` is set, then finishes.
    struct Waiting(std::rc::Rc<std::cell::Cell<bool>>);

    impl Task for Waiting {
        type Output = ();
        fn step(&mut self) -> Step<()> {
            if self.0.get() {
                Step::Done(())
            } else {
                Step::Pending(0.0)
            }
        }
        fn waiting(&self) -> bool {
            !self.0.get()
        }
    }

    #[test]
    fn a_waiting_job_yields_its_turn_without_spinning() {
        let ctx = egui::Context::default();
        let ready = std::rc::Rc::new(std::cell::Cell::new(false));
        let mut job = Sliced::start(&ctx, Waiting(ready.clone()));
        let start = Instant::now();
        sliced::tick();
        // One step, not a budget's worth of them.
        assert!(start.elapsed() < SLICE_BUDGET / 2);
        assert!(matches!(job.poll(), Poll::Running(_)));
        ready.set(true);
        sliced::tick();
        assert!(matches!(job.poll(), Poll::Done(())));
    }
}
