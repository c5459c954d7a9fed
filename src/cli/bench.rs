//! `rasterlab bench`: the cost-of-accuracy measurements ([`crate::accuracy`]) as aligned tables,
//! CSV, or a JSON array of rows `{"topic", "variant", "items", "ns_per_item", "ns_min",
//! "ns_max", "samples", "runs_per_sample", "clock_ns", "clock", "error": {…}}`.

use std::io::Write;

use clap::Args;

use super::{Failure, Format};
use crate::accuracy::{self, Row, Topic};

/// Arguments of `rasterlab bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Measure one topic only: lines, circles, transforms, shading, colour, halftone.
    #[arg(long, value_parser = parse_topic)]
    pub topic: Option<Topic>,
    /// Smaller inputs and shorter timing (a few seconds for every topic in a release build).
    #[arg(long)]
    pub quick: bool,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
}

fn parse_topic(name: &str) -> Result<Topic, String> {
    Topic::from_name(name).ok_or_else(|| {
        let names: Vec<_> = Topic::ALL.iter().map(|t| t.name()).collect();
        format!("unknown topic '{name}' (expected {})", names.join(", "))
    })
}

pub(super) fn run(args: BenchArgs, out: &mut impl Write) -> Result<(), Failure> {
    let topics = match args.topic {
        Some(topic) => vec![topic],
        None => Topic::ALL.to_vec(),
    };
    let mut rows = Vec::new();
    for topic in topics {
        let measured = accuracy::measure(topic, args.quick, &mut |_| true).ok_or_else(|| {
            Failure::Input(format!("the {} measurement stopped early", topic.name()))
        })?;
        if args.format == Format::Table {
            write_table(topic, &measured, out)?;
        }
        rows.extend(measured);
    }
    match args.format {
        Format::Table => {}
        Format::Csv => out.write_all(accuracy::to_csv(&rows).as_bytes())?,
        Format::Json => {
            serde_json::to_writer_pretty(&mut *out, &rows)
                .map_err(|e| Failure::Io(std::io::Error::other(e)))?;
            writeln!(out)?;
        }
    }
    Ok(())
}

/// One topic's rows, in runs of rows that share their error metrics: the time, its spread
/// and count, the place by time (`=` where intervals overlap: tied, not ranked), and `*` for
/// the rows on the Pareto front of time against the run's first metric.
fn write_table(topic: Topic, rows: &[Row], out: &mut impl Write) -> Result<(), Failure> {
    writeln!(out, "{} (time per {})", topic.name(), topic.item_unit())?;
    if let Some(first) = rows.first() {
        writeln!(out, "  ns: the {}", first.method())?;
    }
    let ranks = accuracy::speed_ranks(rows);
    let mut start = 0;
    while start < rows.len() {
        let names: Vec<&str> = rows[start].error.iter().map(|(n, _)| *n).collect();
        let len = rows[start..]
            .iter()
            .take_while(|r| r.error.iter().map(|(n, _)| *n).eq(names.iter().copied()))
            .count();
        let group = &rows[start..start + len];
        let front = names
            .first()
            .map(|first| accuracy::pareto_front(group, first))
            .unwrap_or_default();
        let mut lines: Vec<Vec<String>> = vec![
            [
                "variant",
                "items",
                "ns",
                "min–max, samples × runs",
                "place",
                "front",
            ]
            .into_iter()
            .map(str::to_owned)
            .chain(names.iter().map(|n| (*n).to_owned()))
            .collect(),
        ];
        for (i, row) in group.iter().enumerate() {
            let mut cells = vec![
                row.variant.clone(),
                row.items.to_string(),
                crate::num::ns(row.ns_per_item),
                row.spread(),
                ranks[start + i].to_string(),
                if front.contains(&i) { "*" } else { "" }.to_owned(),
            ];
            cells.extend(row.error.iter().map(|&(_, v)| crate::num::sig(v, 4)));
            lines.push(cells);
        }
        let widths: Vec<usize> = (0..lines[0].len())
            .map(|c| {
                lines
                    .iter()
                    .map(|l| l[c].chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        for line in &lines {
            let cells: Vec<String> = line
                .iter()
                .zip(&widths)
                .enumerate()
                .map(|(c, (cell, &w))| {
                    let pad = w - cell.chars().count();
                    if c == 0 {
                        format!("{cell}{}", " ".repeat(pad))
                    } else {
                        format!("{}{cell}", " ".repeat(pad))
                    }
                })
                .collect();
            writeln!(out, "  {}", cells.join("  ").trim_end())?;
        }
        start += len;
    }
    writeln!(out)?;
    Ok(())
}
