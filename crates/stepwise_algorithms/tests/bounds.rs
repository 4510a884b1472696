//! Bounded runs: every registered algorithm's largest inputs (from its schema's ranges, see
//! `common/bounds.rs`) either build their whole run within the memory budget or are refused with a
//! message that names the problem. Times are measured by `benches/bounds.rs` (release build), not
//! here.

mod common;

use common::{bounds, heap};

#[global_allocator]
static ALLOCATOR: heap::Counting = heap::Counting;

/// Peak heap a run may take while it is built and held.
const HEAP_BUDGET: usize = 256 << 20;

fn reset_heap() -> usize {
    heap::reset_peak();
    heap::live()
}

#[test]
fn every_algorithms_largest_inputs_build_within_the_memory_budget_or_are_refused_clearly() {
    let mut built_runs = 0;
    let mut largest_run = (0, String::new());
    for algorithm in stepwise_algorithms::registry() {
        let id = algorithm.meta().id;
        let mut accepted = 0;
        for candidate in bounds::candidates(algorithm.as_ref()) {
            let built = bounds::build(candidate, reset_heap, heap::peak);
            for refusal in &built.refusals {
                let message = refusal.to_string();
                assert!(
                    message.len() > 10,
                    "{id} {}: terse refusal {message:?}",
                    built.name
                );
            }
            match built.run {
                Ok(run) => {
                    accepted += 1;
                    built_runs += 1;
                    assert!(
                        built.peak <= HEAP_BUDGET,
                        "{id} {}: {} MB of heap for {} steps",
                        built.name,
                        built.peak >> 20,
                        run.total_steps()
                    );
                    if run.total_steps() > largest_run.0 {
                        largest_run = (run.total_steps(), format!("{id} {}", built.name));
                    }
                }
                Err(error) => {
                    let message = error.to_string();
                    assert!(
                        message.len() > 10,
                        "{id} {}: terse refusal {message:?}",
                        built.name
                    );
                }
            }
        }
        assert!(accepted > 0, "{id}: no input builds");
    }
    assert!(built_runs > 200, "only {built_runs} runs built");
    println!("largest run: {} steps ({})", largest_run.0, largest_run.1);
}
