//! Timeline budgets for a long Bresenham line, printed as figures (run with `cargo xtask bench` or
//! `cargo bench -p stepwise_algorithms`):
//!
//! - run to the end through the Timeline (every step recorded, keyframes kept) against a plain loop
//!   of the script's algorithm writing the same pixels into a Vec: the ratio (target <= 3);
//! - seeks to random steps, each followed by reading the step's narration and variables: median and
//!   maximum (target <= 1 ms);
//! - peak heap memory while the timeline is built and held (target <= 64 MB).
//!
//! Times are the best of several runs, and the ratio compares runs made in the same process, so that
//! a busy machine shifts both sides alike.

#![allow(
    clippy::print_stdout,
    reason = "a benchmark reports its figures on stdout"
)]

#[path = "../tests/common/heap.rs"]
mod heap;

use std::hint::black_box;
use std::time::{Duration, Instant};

use stepwise_algorithms::raster::{LineInput, Pixel, bresenham::BresenhamStepper};
use stepwise_core::Timeline;

#[global_allocator]
static ALLOCATOR: heap::Counting = heap::Counting;

const TO: [i64; 2] = [1_000_000, 377_777];
/// Back-to-back pairs of runs (plain loop, timeline) for the ratio.
const PAIRS: usize = 21;
const SEEKS: usize = 2000;

/// The script's first-octant loop, no steps, no records: the baseline.
fn plain_loop(x1: i32, y1: i32) -> Vec<Pixel> {
    let (dx, dy) = (x1, y1);
    let (mut d, east, north_east) = (2 * dy - dx, 2 * dy, 2 * (dy - dx));
    let (mut x, mut y) = (0, 0);
    let mut pixels = Vec::with_capacity(usize::try_from(dx).unwrap_or(0) + 1);
    pixels.push([x, y]);
    while x < x1 {
        if d <= 0 {
            d += east;
        } else {
            d += north_east;
            y += 1;
        }
        x += 1;
        pixels.push([x, y]);
    }
    pixels
}

fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> (Duration, T) {
    let mut best = Duration::MAX;
    let mut last = None;
    for _ in 0..runs {
        let start = Instant::now();
        let value = black_box(f());
        best = best.min(start.elapsed());
        last = Some(value);
    }
    (best, last.expect("at least one run"))
}

fn build() -> Timeline<BresenhamStepper> {
    let input = LineInput {
        from: [0, 0],
        to: TO,
    };
    Timeline::new(BresenhamStepper::new(&input)).expect("within the step limit")
}

/// A small deterministic generator for the seek targets.
fn lcg(state: &mut u64) -> u64 {
    *state = state
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    *state >> 33
}

fn max_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|line| line.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    println!(
        "Bresenham line (0, 0) -> ({}, {}), {} pixels",
        TO[0],
        TO[1],
        TO[0] + 1
    );

    // The ratio is the median over pairs of runs made back to back (in alternating order), so that
    // a busy moment of the machine slows both sides of a pair alike and a few bad pairs do not
    // move the median; the best-of times are printed beside it.
    let mut ratios = Vec::with_capacity(PAIRS);
    let (mut plain_time, mut timeline_time) = (Duration::MAX, Duration::MAX);
    for pair in 0..PAIRS {
        let plain = || best_of(1, || plain_loop(TO[0] as i32, TO[1] as i32)).0;
        let timed = || best_of(1, build).0;
        let (p, t) = if pair % 2 == 0 {
            let p = plain();
            (p, timed())
        } else {
            let t = timed();
            (plain(), t)
        };
        plain_time = plain_time.min(p);
        timeline_time = timeline_time.min(t);
        ratios.push(t.as_secs_f64() / p.as_secs_f64());
    }
    ratios.sort_by(f64::total_cmp);
    let ratio = ratios[ratios.len() / 2];
    let timeline = build();
    assert_eq!(
        timeline.all_items(),
        plain_loop(TO[0] as i32, TO[1] as i32),
        "same pixels"
    );
    println!(
        "run to end: plain loop {:.2} ms, timeline {:.2} ms ({} steps, {} milestones)",
        plain_time.as_secs_f64() * 1e3,
        timeline_time.as_secs_f64() * 1e3,
        timeline.total_steps(),
        timeline.milestones().len()
    );
    println!(
        "run-to-end ratio timeline / plain: median {ratio:.2} of {PAIRS} pairs (range {:.2}-{:.2}; target <= 3)",
        ratios[0],
        ratios[ratios.len() - 1]
    );
    drop(timeline);

    heap::reset_peak();
    let before = heap::live();
    let mut timeline = build();
    let held = heap::live().saturating_sub(before);

    let total = timeline.total_steps();
    let mut state = 0x5eed_u64;
    let mut times = Vec::with_capacity(SEEKS);
    for _ in 0..SEEKS {
        let target = usize::try_from(lcg(&mut state)).unwrap_or(0) % (total + 1);
        let start = Instant::now();
        timeline.seek(target);
        let info = black_box(timeline.info());
        times.push(start.elapsed());
        assert_eq!(timeline.step_index(), target);
        drop(info);
    }
    times.sort();
    let median = times[times.len() / 2];
    let max = times[times.len() - 1];
    println!(
        "seek + narration at {SEEKS} random steps: median {:.1} us, max {:.1} us (target <= 1000 us)",
        median.as_secs_f64() * 1e6,
        max.as_secs_f64() * 1e6
    );
    let peak = heap::peak().saturating_sub(before);
    println!(
        "memory: timeline holds {:.1} MB, peak heap while building and seeking {:.1} MB (target <= 64 MB)",
        held as f64 / 1e6,
        peak as f64 / 1e6
    );
    if let Some(kib) = max_rss_kib() {
        println!(
            "process peak resident set (VmHWM, whole benchmark): {:.1} MB",
            kib as f64 / 1024.0
        );
    }
    black_box(timeline);
    let ok = ratio <= 3.0 && max.as_secs_f64() <= 1e-3 && peak <= 64_000_000;
    println!("budgets: {}", if ok { "met" } else { "NOT met" });
    if !ok {
        // A script relies on the exit status (`cargo xtask bench` stops here).
        std::process::exit(1);
    }
}
