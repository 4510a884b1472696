//! Timeline budgets for the ET/AET fill of a random 10,000-vertex polygon on a 4096 x 4096 grid,
//! printed as figures (`cargo xtask bench`):
//!
//! - run to the end through the Timeline against a plain ET/AET loop with the same exact arithmetic
//!   and no step records: the ratio (target <= 3);
//! - seeks to random steps, each followed by reading the step's narration, variables and tables:
//!   median and maximum (target <= 1 ms).

#![allow(
    clippy::print_stdout,
    reason = "a benchmark reports its figures on stdout"
)]

use std::hint::black_box;
use std::time::{Duration, Instant};

use stepwise_algorithms::polygon::{PolygonInput, SCALE, scanline::ScanlineStepper};
use stepwise_core::Timeline;

const VERTICES: usize = 10_000;
const GRID: f64 = 4096.0;
const RUNS: usize = 3;
const SEEKS: usize = 500;

fn lcg(state: &mut u64) -> u64 {
    *state = state
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    *state >> 11
}

/// A star-shaped random polygon: random angles in order, random radii, integer vertices.
fn random_polygon() -> Vec<[f64; 2]> {
    let mut state = 0x0005_eed5_u64;
    let mut angles: Vec<f64> = (0..VERTICES)
        .map(|_| (lcg(&mut state) % 1_000_000) as f64 / 1_000_000.0 * std::f64::consts::TAU)
        .collect();
    angles.sort_by(f64::total_cmp);
    angles
        .into_iter()
        .map(|angle| {
            let radius = 200.0 + (lcg(&mut state) % 1800) as f64;
            [
                (GRID / 2.0 + radius * angle.cos()).round(),
                (GRID / 2.0 + radius * angle.sin()).round(),
            ]
        })
        .collect()
}

/// The plain ET/AET loop: the same rules and exact fractions, no steps, no records.
fn plain_fill(polygon: &[[i64; 2]]) -> Vec<(i64, i64, i64)> {
    struct Entry {
        end_y: i64,
        num: i128,
        den: i128,
        inc: i128,
    }
    let scale = i128::from(SCALE);
    let ceil = |v: i64| -((-v).div_euclid(SCALE));
    let mut et: Vec<(i64, Entry)> = Vec::new();
    for i in 0..polygon.len() {
        let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
        let (low, high) = if a[1] <= b[1] { (a, b) } else { (b, a) };
        let (first, end) = (ceil(low[1]), ceil(high[1]));
        if first >= end {
            continue;
        }
        let dy = i128::from(high[1] - low[1]);
        let dx = i128::from(high[0] - low[0]);
        let num = i128::from(low[0]) * dy + (i128::from(first) * scale - i128::from(low[1])) * dx;
        et.push((
            first,
            Entry {
                end_y: end,
                num,
                den: scale * dy,
                inc: scale * dx,
            },
        ));
    }
    et.sort_by(|(ya, a), (yb, b)| ya.cmp(yb).then((a.num * b.den).cmp(&(b.num * a.den))));
    let mut spans = Vec::new();
    let mut aet: Vec<Entry> = Vec::new();
    let mut next = 0;
    let mut y = et.first().map_or(0, |(first, _)| *first);
    let mut pending = et.into_iter().peekable();
    while !aet.is_empty() || pending.peek().is_some() {
        while let Some((_, entry)) = pending.next_if(|(first, _)| *first == y) {
            let at = aet.partition_point(|a| a.num * entry.den <= entry.num * a.den);
            aet.insert(at, entry);
            next += 1;
        }
        aet.retain(|a| a.end_y != y);
        for pair in aet.chunks_exact(2) {
            let xl = -((-pair[0].num).div_euclid(pair[0].den)) as i64;
            let xr = -((-pair[1].num).div_euclid(pair[1].den)) as i64;
            if xl < xr {
                spans.push((y, xl, xr - 1));
            }
        }
        y += 1;
        for a in &mut aet {
            a.num += a.inc;
        }
        for i in 1..aet.len() {
            let mut j = i;
            while j > 0 && aet[j - 1].num * aet[j].den > aet[j].num * aet[j - 1].den {
                aet.swap(j - 1, j);
                j -= 1;
            }
        }
    }
    black_box(next);
    spans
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

fn main() {
    let polygon = random_polygon();
    let exact = PolygonInput::single(polygon)
        .to_exact()
        .expect("valid polygon");
    println!("ET/AET fill of a random {VERTICES}-vertex polygon on a {GRID} x {GRID} grid");

    let (plain_time, plain_spans) = best_of(RUNS, || plain_fill(&exact[0]));
    let (timeline_time, timeline) = best_of(RUNS, || {
        Timeline::new(ScanlineStepper::new(exact.clone()).expect("within the bounds"))
            .expect("within the step limit")
    });
    let timeline_spans: Vec<(i64, i64, i64)> = timeline
        .all_items()
        .iter()
        .map(|s| (s.y, s.x_start, s.x_end))
        .collect();
    assert_eq!(timeline_spans, plain_spans, "same spans");
    let ratio = timeline_time.as_secs_f64() / plain_time.as_secs_f64();
    println!(
        "run to end: plain loop {:.1} ms, timeline {:.1} ms ({} steps, {} spans)",
        plain_time.as_secs_f64() * 1e3,
        timeline_time.as_secs_f64() * 1e3,
        timeline.total_steps(),
        plain_spans.len()
    );
    println!("run-to-end ratio timeline / plain: {ratio:.2} (target <= 3)");

    let mut timeline = timeline;
    let total = timeline.total_steps();
    println!(
        "keyframes: {} ({} steps apart on average)",
        timeline.keyframe_count(),
        total / timeline.keyframe_count().max(1)
    );
    let mut state = 0x5eed_u64;
    let mut times = Vec::with_capacity(SEEKS);
    let mut seek_only = Vec::with_capacity(SEEKS);
    for _ in 0..SEEKS {
        let target = usize::try_from(lcg(&mut state)).unwrap_or(0) % (total + 1);
        let start = Instant::now();
        timeline.seek(target);
        let sought = start.elapsed();
        let info = black_box(timeline.info());
        times.push(start.elapsed());
        seek_only.push(sought);
        drop(info);
    }
    seek_only.sort();
    println!(
        "seek alone: median {:.1} us, max {:.1} us",
        seek_only[SEEKS / 2].as_secs_f64() * 1e6,
        seek_only[SEEKS - 1].as_secs_f64() * 1e6
    );
    times.sort();
    let (median, max) = (times[times.len() / 2], times[times.len() - 1]);
    println!(
        "seek + narration + tables at {SEEKS} random steps: median {:.1} us, max {:.1} us (target <= 1000 us)",
        median.as_secs_f64() * 1e6,
        max.as_secs_f64() * 1e6
    );
    let ok = ratio <= 3.0 && max.as_secs_f64() <= 1e-3;
    println!("budgets: {}", if ok { "met" } else { "NOT met" });
    if !ok {
        // A script relies on the exit status (`cargo xtask bench` stops here).
        std::process::exit(1);
    }
}
