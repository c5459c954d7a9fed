//! The cost-of-accuracy readout beside a lesson's variant switch: the current variant's time per
//! item and error, measured on this machine in the background by the same code as the Cost of
//! accuracy lesson and `rasterlab bench`.

use crate::app::widgets::hint::Hint;
use egui::RichText;

use crate::accuracy::{Measurement, Row, Topic};
use crate::app::job::{Job, Poll};
use crate::work;

/// One lesson's readout, remeasured when the variant changes.
pub struct Readout {
    topic: Topic,
    measured: Option<(String, Option<Row>)>,
    job: Option<(Job<Option<Row>>, String)>,
    /// The variant whose measurement failed, and why: not measured again this run.
    failure: Option<(String, String)>,
}

impl Readout {
    /// A readout for `topic`, measured on first show.
    pub fn new(topic: Topic) -> Readout {
        Readout {
            topic,
            measured: None,
            job: None,
            failure: None,
        }
    }

    /// Shows the measurement of `variant` (a [`Row::variant`] name), starting it if needed.
    /// Nothing is shown while measured times are hidden.
    pub fn ui(&mut self, ui: &mut egui::Ui, variant: &str, timings: bool) {
        if !timings {
            return;
        }
        if let Some((job, name)) = &mut self.job {
            match job.poll() {
                Poll::Running(_) => {}
                Poll::Done(row) => {
                    self.measured = Some((name.clone(), row));
                    self.job = None;
                }
                Poll::Stopped => self.job = None,
                Poll::Failed(why) => {
                    self.failure = Some((name.clone(), format!("The measurement failed: {why}")));
                    self.job = None;
                }
            }
        }
        let current = self.measured.as_ref().is_some_and(|(n, _)| n == variant);
        let running = self.job.as_ref().is_some_and(|(_, n)| n == variant);
        let failed = self.failure.as_ref().filter(|(n, _)| n == variant);
        if let Some((_, why)) = failed {
            ui.colored_label(ui.visuals().error_fg_color, why);
            return;
        }
        if !current && !running {
            // One quick variant, in steps of one timed batch (see `accuracy::Measurement`).
            let task = work::map(Measurement::readout(self.topic, variant), |rows| {
                rows.and_then(|rows| rows.into_iter().next())
            });
            let job = Job::start(ui.ctx(), "measuring", task);
            self.job = Some((job, variant.to_owned()));
        }
        let text = match &self.measured {
            Some((name, Some(row))) if name == variant => {
                let errors: Vec<String> = row
                    .error
                    .iter()
                    .map(|(n, v)| format!("{} {}", n.replace('_', " "), crate::num::sig(*v, 3)))
                    .collect();
                format!(
                    "Measured here: {} ns per {} (lower quartile on {}; {}; clock {} ns); {}",
                    crate::num::ns(row.ns_per_item),
                    self.topic.item_unit(),
                    row.clock,
                    row.spread(),
                    crate::num::ns(row.clock_ns),
                    errors.join(", ")
                )
            }
            Some((name, None)) if name == variant => {
                "This variant is not measured in the Cost of accuracy lesson.".to_owned()
            }
            _ => "Measuring this variant's time and error…".to_owned(),
        };
        // Weak, not small: it must stay legible from the back row in presentation mode.
        ui.label(RichText::new(text).weak()).hint(
            "The same measurement as the Cost of accuracy lesson, quick inputs: min–max of \
                 the samples, samples × runs in each",
        );
    }
}
