//! One sort for every element type.
//!
//! `slice::sort_by` is compiled anew for every element type and comparison (about 4 KB of the web
//! module each); sorting by a number goes through one sort of `(key, index)` pairs instead, and
//! only the short loops that read the keys and move the elements are compiled per type.

/// Sorts `items` by `key`, ascending in [`f64::total_cmp`] order; items with equal keys keep
/// their order (a stable sort, as `sort_by(|a, b| key(a).total_cmp(&key(b)))`). For a
/// descending order, negate the key.
pub fn sort_by_number<T>(items: &mut [T], key: impl Fn(&T) -> f64) {
    let keys: Vec<f64> = items.iter().map(key).collect();
    apply(items, sorted_order(&keys));
}

/// The indices of `keys` in sorted order, equal keys by index.
fn sorted_order(keys: &[f64]) -> Vec<usize> {
    let mut pairs: Vec<(f64, usize)> = keys.iter().copied().zip(0..).collect();
    pairs.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    pairs.into_iter().map(|(_, index)| index).collect()
}

/// Moves `items[order[k]]` to position `k` for every `k`, following each cycle of the
/// permutation with swaps.
fn apply<T>(items: &mut [T], mut order: Vec<usize>) {
    const DONE: usize = usize::MAX;
    for start in 0..order.len() {
        let mut here = start;
        while order[here] != DONE {
            let from = order[here];
            order[here] = DONE;
            if from == start {
                break;
            }
            items.swap(here, from);
            here = from;
        }
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    proptest! {
        #[test]
        fn sorts_as_the_standard_stable_sort(
            keys in prop::collection::vec(prop_oneof![
                (-4_i32..4).prop_map(f64::from),
                Just(f64::NAN),
                Just(-0.0),
                Just(f64::INFINITY),
            ], 0..40),
        ) {
            let mut items: Vec<(f64, usize)> = keys.iter().copied().zip(0..).collect();
            let mut expected = items.clone();
            expected.sort_by(|a, b| a.0.total_cmp(&b.0));
            sort_by_number(&mut items, |item| item.0);
            prop_assert_eq!(
                items.iter().map(|item| item.1).collect::<Vec<_>>(),
                expected.iter().map(|item| item.1).collect::<Vec<_>>()
            );
            // Descending by a negated key, as `sort_by(|a, b| b.0.total_cmp(&a.0))`.
            expected.sort_by(|a, b| b.0.total_cmp(&a.0));
            sort_by_number(&mut items, |item| -item.0);
            prop_assert_eq!(
                items.iter().map(|item| item.1).collect::<Vec<_>>(),
                expected.iter().map(|item| item.1).collect::<Vec<_>>()
            );
        }
    }
}
