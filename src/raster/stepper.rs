//! A position in a stepped algorithm, with play/pause: shared by every stepped lesson.
//!
//! The position counts decisions made, `0..=len`. Stepping back is exact because lessons recompute
//! the state at a position from the algorithm (see `LineTrace::step`) instead of undoing it.

use serde::{Deserialize, Serialize};

/// Where a stepped algorithm is, and whether it is playing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stepper {
    /// Decisions made so far, `0..=len`.
    pub position: u64,
    /// Whether playback advances the position with time.
    pub playing: bool,
    /// Playback speed, in steps per second (1 to 60).
    pub steps_per_second: f32,
    /// Time carried over between frames, in seconds, so slow speeds still advance.
    #[serde(skip)]
    carry_s: f32,
    /// Set by play: the first frame's time step is the idle gap before it, not playback time.
    #[serde(skip)]
    just_started: bool,
}

impl Default for Stepper {
    fn default() -> Self {
        Stepper {
            position: 0,
            playing: false,
            steps_per_second: 4.0,
            carry_s: 0.0,
            just_started: false,
        }
    }
}

impl Stepper {
    /// Slowest and fastest playback, in steps per second.
    pub const SPEED_RANGE: std::ops::RangeInclusive<f32> = 1.0..=60.0;

    /// One step forward, stopping at `len`.
    pub fn step(&mut self, len: u64) {
        self.position = (self.position + 1).min(len);
        if self.position == len {
            self.playing = false;
        }
    }

    /// One step back, stopping at 0.
    pub fn back(&mut self) {
        self.position = self.position.saturating_sub(1);
        self.playing = false;
    }

    /// Back to the start, paused.
    pub fn reset(&mut self) {
        self.position = 0;
        self.playing = false;
        self.carry_s = 0.0;
    }

    /// To the end, paused.
    pub fn run_to_end(&mut self, len: u64) {
        self.position = len;
        self.playing = false;
    }

    /// Play or pause; playing from the end starts again from 0.
    pub fn toggle_play(&mut self, len: u64) {
        if !self.playing && self.position >= len {
            self.position = 0;
        }
        self.playing = !self.playing && len > 0;
        self.carry_s = 0.0;
        self.just_started = self.playing;
    }

    /// Keeps the position in `0..=len` after the algorithm's input changed.
    pub fn clamp(&mut self, len: u64) {
        self.position = self.position.min(len);
        if self.position == len {
            self.playing = false;
        }
    }

    /// Advances playback by `dt_s` seconds; returns whether the position moved.
    pub fn advance(&mut self, dt_s: f32, len: u64) -> bool {
        if !self.playing {
            return false;
        }
        if std::mem::take(&mut self.just_started) {
            return false;
        }
        self.carry_s += dt_s.max(0.0);
        let period_s = 1.0 / self.steps_per_second.clamp(1.0, 60.0);
        let mut moved = false;
        while self.carry_s >= period_s && self.playing {
            self.carry_s -= period_s;
            self.step(len);
            moved = true;
        }
        moved
    }

    /// Seconds until the next playback step, for scheduling a repaint; `None` when paused.
    pub fn next_step_in_s(&self) -> Option<f32> {
        let period_s = 1.0 / self.steps_per_second.clamp(1.0, 60.0);
        self.playing.then(|| (period_s - self.carry_s).max(0.0))
    }
}

impl crate::lessons::Check for Stepper {
    fn check(&self) -> Result<(), String> {
        let speed = f64::from(self.steps_per_second);
        let (low, high) = Stepper::SPEED_RANGE.into_inner();
        crate::lessons::within("speed", speed, f64::from(low)..=f64::from(high))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn playback_stops_at_the_end() {
        let mut s = Stepper::default();
        s.toggle_play(3);
        assert!(
            !s.advance(10.0, 3),
            "the idle gap before Play is not played back"
        );
        assert!(s.advance(10.0, 3));
        assert_eq!(s.position, 3);
        assert!(!s.playing);
        assert!(!s.advance(1.0, 3));
    }

    #[test]
    fn slow_playback_accumulates_time() {
        let mut s = Stepper {
            steps_per_second: 2.0,
            ..Stepper::default()
        };
        s.toggle_play(10);
        s.advance(5.0, 10);
        assert!(!s.advance(0.3, 10));
        assert!(s.advance(0.3, 10));
        assert_eq!(s.position, 1);
    }

    #[test]
    fn back_and_reset_stay_in_range() {
        let mut s = Stepper::default();
        s.back();
        assert_eq!(s.position, 0);
        s.run_to_end(5);
        s.back();
        assert_eq!(s.position, 4);
        s.reset();
        assert_eq!(s.position, 0);
    }
}
