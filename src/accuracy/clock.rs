//! The clocks a measurement is timed by. Where the platform has one (Linux, macOS), the timed
//! thread's own CPU clock: it stands still while other programs have the core, so a sample
//! another program interrupted still measures only the work. Elsewhere (Windows, whose thread
//! clock ticks every 15.6 ms, and a browser tab) the wall clock, on which the lower quartile of
//! short samples does that job as well as it can (see [`super`]).

/// A monotonic clock in nanoseconds from an arbitrary start. The timing routine takes it as a
/// parameter so that a test can give it a deterministic cost model.
pub trait Clock: Send {
    /// Nanoseconds since this clock's start; never decreases. A thread's clock is read on the
    /// thread whose time it is: a sample reads its start and end in one step.
    fn now_ns(&mut self) -> u64;

    /// What it measures, as the tables name it.
    fn name(&self) -> &'static str;
}

/// The wall clock: `web_time::Instant`, which is std's natively and `performance.now()` in a
/// browser (where std's `Instant::now` panics).
pub struct WallClock(web_time::Instant);

impl WallClock {
    /// A clock starting now.
    pub fn new() -> WallClock {
        WallClock(web_time::Instant::now())
    }
}

impl Default for WallClock {
    fn default() -> Self {
        WallClock::new()
    }
}

impl Clock for WallClock {
    fn now_ns(&mut self) -> u64 {
        // u64 nanoseconds last 584 years.
        self.0.elapsed().as_nanos() as u64
    }

    fn name(&self) -> &'static str {
        "the wall clock"
    }
}

/// The CPU time of the thread that reads it (`CLOCK_THREAD_CPUTIME_ID`).
#[cfg(any(target_os = "linux", target_os = "macos"))]
pub struct ThreadClock;

#[cfg(any(target_os = "linux", target_os = "macos"))]
impl Clock for ThreadClock {
    fn now_ns(&mut self) -> u64 {
        let t = rustix::time::clock_gettime(rustix::time::ClockId::ThreadCPUTime);
        // A thread's CPU time is never negative.
        (t.tv_sec.max(0) as u64)
            .saturating_mul(1_000_000_000)
            .saturating_add(t.tv_nsec.max(0) as u64)
    }

    fn name(&self) -> &'static str {
        "the thread's CPU time"
    }
}

/// The clock measurements are timed by here: the thread's CPU time where the platform has it,
/// else the wall clock.
pub fn best() -> Box<dyn Clock> {
    #[cfg(any(target_os = "linux", target_os = "macos"))]
    return Box::new(ThreadClock);
    #[cfg(not(any(target_os = "linux", target_os = "macos")))]
    Box::new(WallClock::new())
}

/// The smallest step of `clock` seen in three ticks, in nanoseconds (0 if it never moved in
/// 10⁷ reads).
pub(super) fn resolution_ns(clock: &mut dyn Clock) -> u64 {
    let mut best = u64::MAX;
    for _ in 0..3 {
        let start = clock.now_ns();
        let mut now = start;
        for _ in 0..10_000_000 {
            now = clock.now_ns();
            if now != start {
                break;
            }
        }
        if now > start {
            best = best.min(now - start);
        }
    }
    if best == u64::MAX { 0 } else { best }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thread_clock_stands_still_while_the_thread_sleeps() {
        let mut clock = best();
        let before = clock.now_ns();
        std::thread::sleep(std::time::Duration::from_millis(30));
        let slept = clock.now_ns() - before;
        if clock.name() == "the thread's CPU time" {
            assert!(slept < 10_000_000, "{slept} ns of CPU time asleep");
        } else {
            assert!(slept >= 30_000_000, "{slept} ns of wall clock in 30 ms");
        }
        let mut spun = 0u64;
        let start = clock.now_ns();
        while clock.now_ns() - start < 2_000_000 {
            spun = std::hint::black_box(spun + 1);
        }
        assert!(spun > 0);
    }
}
