//! The running product of a composite transform, shared by the 2D and 3D compositions: which
//! operation is being folded in, its matrix, the product so far, and the product being formed
//! entry by entry; how a run records the folding, and the tables a step shows.
//!
//! A new operation's matrix multiplies the product from the left (`M = M_k · M`), because it acts
//! after all the operations before it. The first operation is the product at once; each later
//! one is formed entry by entry (listing-line steps, so that "next milestone" steps over them) and
//! then completed (a write milestone).

use stepwise_core::{Milestone, Table};

use super::matrix::{Matrix, PartialProduct};
use crate::trace::{Recorder, Snapshot};

/// The composition of the operations folded in so far.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Composition<const N: usize> {
    /// The operation being folded in (0-based), if any.
    pub k: Option<usize>,
    /// Its matrix M_k.
    pub op_matrix: Option<Matrix<N>>,
    /// The product of the operations folded in so far.
    pub product: Matrix<N>,
    /// How many operations the product holds.
    pub folded: usize,
    /// The product being formed entry by entry.
    pub partial: Option<PartialProduct<N>>,
}

/// The listing lines a fold records: one entry of the product, and the product complete.
#[derive(Debug, Clone, Copy)]
pub struct FoldLines<L> {
    /// `(M_k · M)[i][j] = row i of M_k · column j of M`.
    pub entry: L,
    /// `M = M_k · M`.
    pub product: L,
}

impl<const N: usize> Composition<N> {
    /// The step's tables: M_k with its `formula`, the product being formed, and M so far.
    pub fn tables(&self, formula: impl Fn(usize) -> String) -> Vec<Table> {
        let mut tables = Vec::new();
        if let (Some(k), Some(m)) = (self.k, self.op_matrix) {
            tables.push(m.table(format!("M_{} = {}", k + 1, formula(k))));
        }
        if let Some(partial) = &self.partial {
            let k = self.k.unwrap_or(0) + 1;
            tables.push(partial.table(format!("M_{k} · M, entry by entry")));
        }
        tables.push(self.product.table(format!("M = {}", self.name())));
        tables
    }

    /// The product's name: `I`, `M_1`, `M_3 · M_2 · M_1`.
    pub fn name(&self) -> String {
        if self.folded == 0 {
            return "I".to_owned();
        }
        let names: Vec<String> = (1..=self.folded).rev().map(|i| format!("M_{i}")).collect();
        names.join(" · ")
    }
}

/// Folds `m`, the matrix of operation `k` (of `count`), into the composition that `part` picks
/// from the state: records each entry of `M_k · M` and then the complete product, which is
/// written (`done`) when it is the last operation's.
pub(crate) fn record_fold<S: Snapshot, const N: usize, L: Into<u16> + Copy>(
    rec: &mut Recorder<S>,
    st: &mut S,
    part: fn(&mut S) -> &mut Composition<N>,
    (k, count, m): (usize, usize, Matrix<N>),
    lines: FoldLines<L>,
    done: impl FnOnce(Matrix<N>) -> S::Item,
) {
    let composition = part(st);
    if composition.folded == 0 {
        composition.product = m;
        composition.folded = 1;
        let written = if count == 1 {
            vec![done(m)]
        } else {
            Vec::new()
        };
        rec.write(
            lines.product,
            Milestone::Write,
            "M = M_1 · I = M_1: the first operation is the whole product so far.",
            st,
            written,
        );
        return;
    }
    // Entry by entry: row i of M_k times column j of the product so far.
    composition.partial = Some(PartialProduct::new(m, composition.product));
    for i in 0..N {
        for j in 0..N {
            let sum = part(st)
                .partial
                .as_mut()
                .map(|partial| partial.compute(i, j))
                .unwrap_or_default();
            rec.line(
                lines.entry,
                format!(
                    "Entry ({}, {}): row {} of M_{} times column {} of M: {sum}.",
                    i + 1,
                    j + 1,
                    i + 1,
                    k + 1,
                    j + 1
                ),
                st,
            );
        }
    }
    let composition = part(st);
    composition.product = m.mul(&composition.product);
    composition.partial = None;
    composition.folded = k + 1;
    let product = composition.product;
    let narration = format!(
        "M = {}: M_{} stands on the left because it acts after the operations before it.",
        composition.name(),
        k + 1
    );
    let written = if k + 1 == count {
        vec![done(product)]
    } else {
        Vec::new()
    };
    rec.write(lines.product, Milestone::Write, narration, st, written);
}
