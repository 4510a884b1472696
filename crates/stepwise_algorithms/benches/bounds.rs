//! Bounded runs: every algorithm's largest inputs (its example, its presets, and both pushed to the
//! ends of every field's range, see `tests/common/bounds.rs`) built whole, with the figures printed
//! per algorithm for the slowest input that validation accepts:
//!
//! - the time to build the whole timeline (budget 2 s) and the peak heap while building it and
//!   holding it (budget 256 MB);
//! - 1,000 seeks to random steps, each followed by reading the step's narration, variables and
//!   tables as the app does: median and maximum (budget 1 ms each), each seek's time the median
//!   of three timings of it from the same place; and the same followed by the step's scene (timed
//!   once), for information.
//!
//! Run with `cargo xtask bench` or `cargo bench -p stepwise_algorithms --bench bounds`; exits 1 when
//! an algorithm misses a budget.

#![allow(
    clippy::print_stdout,
    reason = "a benchmark reports its figures on stdout"
)]

#[path = "../tests/common/bounds.rs"]
mod bounds;
#[path = "../tests/common/heap.rs"]
mod heap;

use std::hint::black_box;
use std::process::ExitCode;
use std::time::{Duration, Instant};

#[global_allocator]
static ALLOCATOR: heap::Counting = heap::Counting;

const BUILD_BUDGET: Duration = Duration::from_secs(2);
const HEAP_BUDGET: usize = 256 << 20;
const SEEK_BUDGET: Duration = Duration::from_millis(1);
const SEEKS: usize = 1000;

/// Starts a peak measurement; returns the bytes live now.
fn reset_heap() -> usize {
    heap::reset_peak();
    heap::live()
}

fn xorshift(state: &mut u64) -> u64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    *state
}

/// How often each seek is timed; its time is the median of these. A seek is deterministic (the
/// same replay from the same cursor), so a timing far above the others is the machine (another
/// process, a page fault): the maximum over 1,000 seeks then measures the worst seek, not the
/// worst single interruption.
const REPEATS: usize = 3;

/// Random seeks over `run`, each followed by the step's info, then by its scene: the median and
/// maximum time of each.
fn seeks(run: &mut dyn stepwise_core::Run) -> ((Duration, Duration), (Duration, Duration)) {
    let total = run.total_steps();
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut with_info = Vec::with_capacity(SEEKS);
    let mut with_scene = Vec::with_capacity(SEEKS);
    let mut from = 0;
    for _ in 0..SEEKS {
        let target = (xorshift(&mut state) % (total as u64 + 1)) as usize;
        let mut timings = [Duration::ZERO; REPEATS];
        for timing in &mut timings {
            run.seek(from);
            let start = Instant::now();
            run.seek(target);
            black_box(run.info());
            *timing = start.elapsed();
        }
        timings.sort_unstable();
        let info = timings[REPEATS / 2];
        // The scene, for information, is timed once (some take tens of milliseconds).
        let start = Instant::now();
        black_box(run.scene());
        with_info.push(info);
        with_scene.push(info + start.elapsed());
        from = target;
    }
    (median_and_max(with_info), median_and_max(with_scene))
}

fn median_and_max(mut times: Vec<Duration>) -> (Duration, Duration) {
    times.sort_unstable();
    (times[times.len() / 2], times[times.len() - 1])
}

fn ms(duration: Duration) -> f64 {
    duration.as_secs_f64() * 1e3
}

fn main() -> ExitCode {
    let mut missed = Vec::new();
    println!(
        "{:<28} {:>10} {:>9} {:>9} {:>17} {:>17} {:>7}  slowest input",
        "algorithm",
        "steps",
        "build ms",
        "heap MB",
        "seek+info med/max",
        "+scene med/max",
        "refused"
    );
    // `STEPWISE_BOUNDS=<part of an id>` measures only the matching algorithms, naming each input
    // before it is built (to find the one that breaks a budget).
    let only = std::env::var("STEPWISE_BOUNDS").ok();
    for algorithm in stepwise_algorithms::registry() {
        let id = algorithm.meta().id;
        if only
            .as_ref()
            .is_some_and(|part| !id.contains(part.as_str()))
        {
            continue;
        }
        let mut slowest: Option<(Duration, usize, String, Box<dyn stepwise_core::Run>)> = None;
        let mut refused = 0;
        for candidate in bounds::candidates(algorithm.as_ref()) {
            if only.is_some() {
                println!("  building {id}: {}", candidate.name);
            }
            let built = bounds::build(candidate, reset_heap, heap::peak);
            if only.is_some()
                && let Some(last) = built.refusals.last()
            {
                println!("    {} refused, the last: {last}", built.refusals.len());
            }
            refused += built.refusals.len();
            let Ok(run) = built.run else {
                refused += 1;
                continue;
            };
            if slowest
                .as_ref()
                .is_none_or(|(time, ..)| built.build > *time)
            {
                slowest = Some((built.build, built.peak, built.name, run));
            }
        }
        let Some((build, peak, name, mut run)) = slowest else {
            println!("{id:<28} every input refused");
            missed.push(format!("{id}: no input builds"));
            continue;
        };
        let total = run.total_steps();
        let ((info_median, info_max), (scene_median, scene_max)) = seeks(run.as_mut());
        println!(
            "{id:<28} {total:>10} {:>9.1} {:>9.1} {:>8.3}/{:<8.3} {:>8.3}/{:<8.3} {refused:>7}  {name}",
            ms(build),
            peak as f64 / f64::from(1 << 20),
            ms(info_median),
            ms(info_max),
            ms(scene_median),
            ms(scene_max),
        );
        if build > BUILD_BUDGET {
            missed.push(format!("{id}: build {:.0} ms", ms(build)));
        }
        if peak > HEAP_BUDGET {
            missed.push(format!("{id}: heap {} MB", peak >> 20));
        }
        if info_median > SEEK_BUDGET || info_max > SEEK_BUDGET {
            missed.push(format!(
                "{id}: seek median {:.3} ms, max {:.3} ms",
                ms(info_median),
                ms(info_max)
            ));
        }
    }
    println!(
        "budgets: build {} ms, heap {} MB, seek+info {} ms (median and max over {SEEKS} random steps)",
        BUILD_BUDGET.as_millis(),
        HEAP_BUDGET >> 20,
        SEEK_BUDGET.as_millis()
    );
    if missed.is_empty() {
        println!("bounds: every algorithm within its budgets");
        ExitCode::SUCCESS
    } else {
        println!("bounds: missed: {}", missed.join("; "));
        ExitCode::FAILURE
    }
}
