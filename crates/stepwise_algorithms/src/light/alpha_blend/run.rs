//! The two listings, the state after each line, and the recorded runs with their narration.

use stepwise_core::{Milestone, Scene, StepInfo, Table};

use super::{AlphaBlendInput, Layer, Order, back_to_front, closed_form, front_to_back, weight};
use crate::color::{num, triple};
use crate::trace::{Recorder, Snapshot, TraceStepper};

stepwise_core::listing! {
    /// The lines of the front-to-back listing.
    pub enum FrontLine {
        /// Nothing seen, everything passes.
        Start => "T = 1;   I = (0, 0, 0)              -- transmittance, colour so far",
        /// One layer's term of (8.27).
        Layer => "for i = 1..N, front first:   I = I + α_i T I_i;   T = T (1 - α_i)",
        /// Nothing gets through any more.
        Hidden => "  if T = 0: stop                   -- everything behind is hidden",
        /// What is left reaches the background.
        Background => "I = I + T · background              -- an opaque last layer, α = 1",
        /// The result.
        Return => "return I",
    }
}

stepwise_core::listing! {
    /// The lines of the back-to-front listing.
    pub enum BackLine {
        /// The background first.
        Start => "C = background",
        /// One layer over what lies behind it.
        Layer => "for i = N..1, back first:   C = α_i I_i + (1 - α_i) C   -- layer i over C",
        /// The result.
        Return => "return C",
    }
}

/// What is written for good: the colour seen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Written {
    /// The blended colour.
    Color([f64; 3]),
}

/// The other evaluations, shown at the end: the same layers in the other order of evaluation,
/// (8.27) summed term by term, and the layers reordered.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The other order of evaluation.
    pub other: [f64; 3],
    /// (8.27) with the background as the last term.
    pub closed: [f64; 3],
    /// For each k, the colour with layers k and k + 1 swapped.
    pub swaps: Vec<[f64; 3]>,
    /// The colour with the layers in reverse order.
    pub reversed: [f64; 3],
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct BlendState {
    /// The layers, front first.
    pub layers: Vec<Layer>,
    /// The background.
    pub background: [f64; 3],
    /// The order of evaluation.
    pub order: Order,
    /// The layer the last step worked on (`layers.len()` for the background).
    pub current: Option<usize>,
    /// Front to back: T before each layer passed so far (the product ∏_{b<i} (1 - α_b)).
    pub before: Vec<f64>,
    /// Front to back: the transmittance T; back to front: unused.
    pub transmittance: f64,
    /// Front to back: I so far; back to front: C so far. `None` before the start.
    pub colour: Option<[f64; 3]>,
    /// Back to front: C after each layer passed so far, from the back.
    pub after: Vec<(usize, [f64; 3])>,
    /// Front to back: the background's weight, once added.
    pub background_weight: Option<f64>,
    /// Front to back: the layer after which T reached 0.
    pub hidden_after: Option<usize>,
    /// The result, once returned.
    pub result: Option<[f64; 3]>,
    /// The other evaluations, at the end.
    pub comparison: Option<Comparison>,
}

impl BlendState {
    fn new(input: &AlphaBlendInput) -> Self {
        Self {
            layers: input.layers.0.clone(),
            background: input.background,
            order: input.order,
            current: None,
            before: Vec::new(),
            transmittance: 1.0,
            colour: None,
            after: Vec::new(),
            background_weight: None,
            hidden_after: None,
            result: None,
            comparison: None,
        }
    }

    /// Whether layer `i` has been worked on.
    pub fn passed(&self, i: usize) -> bool {
        match self.order {
            Order::FrontToBack => i < self.before.len(),
            Order::BackToFront => self.after.iter().any(|(k, _)| *k == i),
        }
    }

    /// Whether layer `i` lies behind an opaque layer that the front-to-back run stopped at.
    pub fn hidden(&self, i: usize) -> bool {
        self.hidden_after.is_some_and(|k| i > k)
    }

    /// The rows of the weights table.
    pub(super) fn weight_rows(&self) -> Vec<Vec<String>> {
        let count = self.layers.len();
        let finished = self.result.is_some();
        let mut rows: Vec<Vec<String>> = self
            .layers
            .iter()
            .enumerate()
            .map(|(i, layer)| {
                let known = match self.order {
                    Order::FrontToBack => self.before.get(i).map(|t| (num(*t), layer.alpha * t)),
                    // Back to front never forms the weights; at the end they are shown from
                    // their products, for comparison.
                    Order::BackToFront => finished.then(|| {
                        (
                            num(weight_product(&self.layers, i)),
                            weight(&self.layers, i),
                        )
                    }),
                };
                let (t, w) = match known {
                    Some((t, w)) => (t, num(w)),
                    None if self.hidden(i) => ("0".to_owned(), "0 (hidden)".to_owned()),
                    None => ("-".to_owned(), "-".to_owned()),
                };
                let c = self
                    .after
                    .iter()
                    .find(|(k, _)| *k == i)
                    .map_or_else(|| "-".to_owned(), |(_, c)| triple(*c));
                let mut row = vec![
                    (i + 1).to_string(),
                    triple(layer.color),
                    num(layer.alpha),
                    t,
                    w,
                ];
                if self.order == Order::BackToFront {
                    row.push(c);
                }
                row
            })
            .collect();
        let (product, background_weight) = match self.order {
            Order::FrontToBack if self.hidden_after.is_some() => {
                ("0".to_owned(), "0 (hidden)".to_owned())
            }
            Order::FrontToBack => self
                .background_weight
                .map_or_else(|| ("-".to_owned(), "-".to_owned()), |w| (num(w), num(w))),
            Order::BackToFront if finished => {
                let w = weight(&self.layers, count);
                (num(w), num(w))
            }
            Order::BackToFront => ("-".to_owned(), "-".to_owned()),
        };
        let mut row = vec![
            "back".to_owned(),
            triple(self.background),
            "1".to_owned(),
            product,
            background_weight,
        ];
        if self.order == Order::BackToFront {
            row.push(if self.colour.is_some() {
                triple(self.background)
            } else {
                "-".to_owned()
            });
        }
        rows.push(row);
        rows
    }
}

/// ∏_{b<i} (1 - α_b), written out.
fn weight_product(layers: &[Layer], i: usize) -> f64 {
    layers[..i].iter().map(|layer| 1.0 - layer.alpha).product()
}

impl Snapshot for BlendState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let current = self.current.map_or_else(
            || "-".to_owned(),
            |i| {
                if i == self.layers.len() {
                    "background".to_owned()
                } else {
                    (i + 1).to_string()
                }
            },
        );
        let colour = self.colour.map_or_else(|| "-".to_owned(), triple);
        let result = self.result.map_or_else(|| "-".to_owned(), triple);
        match self.order {
            Order::FrontToBack => info
                .var("i", current)
                .var("T", num(self.transmittance))
                .var("I", colour)
                .var("result", result),
            Order::BackToFront => info
                .var("i", current)
                .var("C", colour)
                .var("result", result),
        }
    }

    fn tables(&self) -> Vec<Table> {
        let Some(comparison) = &self.comparison else {
            return Vec::new();
        };
        let Some(result) = self.result else {
            return Vec::new();
        };
        let (this, other) = match self.order {
            Order::FrontToBack => ("front to back (this run)", "back to front"),
            Order::BackToFront => ("back to front (this run)", "front to back"),
        };
        let same = |c: [f64; 3]| {
            if close(c, result) {
                "same".to_owned()
            } else {
                "differs".to_owned()
            }
        };
        let mut rows = vec![
            vec![this.to_owned(), triple(result), String::new()],
            vec![
                other.to_owned(),
                triple(comparison.other),
                same(comparison.other),
            ],
            vec![
                "(8.27) term by term".to_owned(),
                triple(comparison.closed),
                same(comparison.closed),
            ],
        ];
        for (k, swapped) in comparison.swaps.iter().enumerate() {
            rows.push(vec![
                format!("layers {} and {} swapped", k + 1, k + 2),
                triple(*swapped),
                same(*swapped),
            ]);
        }
        if self.layers.len() > 2 {
            rows.push(vec![
                "layers reversed".to_owned(),
                triple(comparison.reversed),
                same(comparison.reversed),
            ]);
        }
        vec![Table {
            title: "order of evaluation vs. order of the layers".to_owned(),
            columns: vec!["evaluated", "colour", ""],
            rows,
            highlight: None,
        }]
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        self.picture()
    }
}

/// Whether two colours agree up to rounding.
pub(super) fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() < 1e-9)
}

/// `(0.1, 0.2, 0.3)` times a number, written out: `0.5 · (0.1, 0.2, 0.3)`.
fn times(factor: f64, colour: [f64; 3]) -> String {
    format!("{} · {}", num(factor), triple(colour))
}

/// Records the run in the order the input asks for.
pub fn run(input: &AlphaBlendInput) -> TraceStepper<BlendState> {
    match input.order {
        Order::FrontToBack => run_front_to_back(input),
        Order::BackToFront => run_back_to_front(input),
    }
}

#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
fn run_front_to_back(input: &AlphaBlendInput) -> TraceStepper<BlendState> {
    let layers = &input.layers.0;
    let mut st = BlendState::new(input);
    let mut rec = Recorder::new(intro(input), &st);
    let mut seen = [0.0; 3];
    st.colour = Some(seen);
    rec.line(
        FrontLine::Start,
        "Front to back: nothing has been seen yet, I = (0, 0, 0), and all the light from \
         behind still gets through, T = 1.",
        &st,
    );
    for (i, layer) in layers.iter().enumerate() {
        let t = st.transmittance;
        let w = layer.alpha * t;
        let added = layer.color.map(|c| w * c);
        for (k, value) in seen.iter_mut().enumerate() {
            *value += added[k];
        }
        let after = t * (1.0 - layer.alpha);
        st.before.push(t);
        st.current = Some(i);
        st.colour = Some(seen);
        st.transmittance = after;
        let note = if layer.alpha == 0.0 {
            " α = 0: a clear layer adds nothing and lets everything through.".to_owned()
        } else if layer.alpha >= 1.0 {
            " α = 1: the layer is opaque, nothing from behind it gets through.".to_owned()
        } else {
            String::new()
        };
        rec.line(
            FrontLine::Layer,
            format!(
                "Layer {}: weight α_{} T = {} · {} = {} (α_i ∏_(b<i) (1 - α_b) of 8.27), adding \
                 {} = {}, so I = {}. T = {} · (1 - {}) = {} of the light from behind still gets \
                 through.{note}",
                i + 1,
                i + 1,
                num(layer.alpha),
                num(t),
                num(w),
                times(w, layer.color),
                triple(added),
                triple(seen),
                num(t),
                num(layer.alpha),
                num(after)
            ),
            &st,
        );
        if after == 0.0 {
            st.hidden_after = Some(i);
            let behind = match layers.len() - (i + 1) {
                0 => "the background is hidden".to_owned(),
                1 => format!("layer {} and the background are hidden", i + 2),
                2 => format!(
                    "layers {} and {} and the background are hidden",
                    i + 2,
                    i + 3
                ),
                _ => {
                    format!(
                        "layers {} to {} and the background are hidden",
                        i + 2,
                        layers.len()
                    )
                }
            };
            rec.write(
                FrontLine::Hidden,
                Milestone::Phase,
                format!(
                    "T = 0: {behind}, with weight 0 each. Front to back can stop here, which \
                     back to front cannot: it has to start at the background."
                ),
                &st,
                Vec::new(),
            );
            break;
        }
    }
    if st.hidden_after.is_none() {
        let t = st.transmittance;
        let added = input.background.map(|c| t * c);
        for (k, value) in seen.iter_mut().enumerate() {
            *value += added[k];
        }
        st.current = Some(layers.len());
        st.colour = Some(seen);
        st.background_weight = Some(t);
        st.transmittance = 0.0;
        rec.line(
            FrontLine::Background,
            format!(
                "The background is an opaque last layer (α = 1): its weight is what is left, \
                 T = {}, adding {} = {}, so I = {}. The weights add up to 1.",
                num(t),
                times(t, input.background),
                triple(added),
                triple(seen)
            ),
            &st,
        );
    }
    finish(
        &mut rec,
        &mut st,
        seen,
        FrontLine::Return,
        back_to_front(layers, input.background),
        "back to front, C = α_i I_i + (1 - α_i) C from the background forwards,",
    );
    rec.finish()
}

fn run_back_to_front(input: &AlphaBlendInput) -> TraceStepper<BlendState> {
    let layers = &input.layers.0;
    let mut st = BlendState::new(input);
    let mut rec = Recorder::new(intro(input), &st);
    let mut c = input.background;
    st.colour = Some(c);
    st.current = Some(layers.len());
    rec.line(
        BackLine::Start,
        format!(
            "Back to front: start with what lies furthest back, the background C = {}.",
            triple(c)
        ),
        &st,
    );
    for (i, layer) in layers.iter().enumerate().rev() {
        let before = c;
        c = super::over(layer, c);
        st.current = Some(i);
        st.colour = Some(c);
        st.after.push((i, c));
        let note = if layer.alpha == 0.0 {
            " α = 0: a clear layer leaves C as it was."
        } else if layer.alpha >= 1.0 {
            " α = 1: the layer is opaque and covers everything behind it."
        } else {
            ""
        };
        rec.line(
            BackLine::Layer,
            format!(
                "Layer {} over C: C = α_{} I_{} + (1 - α_{}) C = {} + {} = {}.{note}",
                i + 1,
                i + 1,
                i + 1,
                i + 1,
                times(layer.alpha, layer.color),
                times(1.0 - layer.alpha, before),
                triple(c)
            ),
            &st,
        );
    }
    finish(
        &mut rec,
        &mut st,
        c,
        BackLine::Return,
        front_to_back(layers, input.background),
        "front to back, with the running transmittance T,",
    );
    rec.finish()
}

/// The first narration: how many layers on which background.
fn intro(input: &AlphaBlendInput) -> String {
    let count = input.layers.0.len();
    format!(
        "{} in front of the background {}, the front one first; the colour seen through them \
         is the sum (8.27).",
        if count == 1 {
            "One layer".to_owned()
        } else {
            format!("{count} layers")
        },
        triple(input.background)
    )
}

/// Records the last line: the result, the other order of evaluation, and a swap of layers.
fn finish(
    rec: &mut Recorder<BlendState>,
    st: &mut BlendState,
    result: [f64; 3],
    line: impl Into<u16>,
    other: [f64; 3],
    other_name: &str,
) {
    let layers = st.layers.clone();
    let background = st.background;
    let swaps: Vec<[f64; 3]> = (0..layers.len().saturating_sub(1))
        .map(|k| {
            let mut swapped = layers.clone();
            swapped.swap(k, k + 1);
            back_to_front(&swapped, background)
        })
        .collect();
    let reversed: Vec<Layer> = layers.iter().rev().copied().collect();
    let comparison = Comparison {
        other,
        closed: closed_form(&layers, background),
        swaps,
        reversed: back_to_front(&reversed, background),
    };
    let agree = if close(other, result) && close(comparison.closed, result) {
        "the same colour, as does (8.27) summed term by term: the order of evaluation does not \
         matter"
            .to_owned()
    } else {
        format!(
            "{} and (8.27) gives {}",
            triple(other),
            triple(comparison.closed)
        )
    };
    let swap = swap_text(&layers, result, &comparison.swaps);
    st.current = None;
    st.result = Some(result);
    st.comparison = Some(comparison);
    rec.write(
        line,
        Milestone::Write,
        format!(
            "Done: the colour seen is {}. Evaluated {other_name} it comes out as {agree}. {swap}",
            triple(result)
        ),
        st,
        vec![Written::Color(result)],
    );
}

/// What swapping neighbours does: the first swap that changes the colour, and why.
fn swap_text(layers: &[Layer], result: [f64; 3], swaps: &[[f64; 3]]) -> String {
    if layers.len() < 2 {
        return "With one layer there is no order to change.".to_owned();
    }
    match swaps
        .iter()
        .enumerate()
        .find(|(_, swapped)| !close(**swapped, result))
    {
        Some((k, swapped)) => {
            let in_front = if k == 0 {
                String::new()
            } else {
                format!("∏_(b<{}) (1 - α_b) · ", k + 1)
            };
            format!(
                "The order of the layers does matter: with layers {} and {} swapped the colour \
                 is {} (the \"over\" operator is not commutative; the difference is \
                 {in_front}α_{} α_{} (I_{} - I_{})).",
                k + 1,
                k + 2,
                triple(*swapped),
                k + 1,
                k + 2,
                k + 1,
                k + 2
            )
        }
        None => "Swapping neighbouring layers changes nothing here: in each pair one layer is \
                 clear or hidden, or both have the same colour, so the difference \
                 ∏_(b<k) (1 - α_b) · α_k α_(k+1) (I_k - I_(k+1)) is 0."
            .to_owned(),
    }
}
