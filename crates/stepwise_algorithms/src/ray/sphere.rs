//! A ray against a sphere: the quadratic |R_0 + t R_d - C|² = r² in t, its discriminant, and its
//! roots computed without cancellation. The intersection most ray-traced scenes spend their time
//! in, stepped like the slab test.
//!
//! ```
//! use stepwise_algorithms::ray::sphere::{SphereInput, sphere_test};
//!
//! let input = SphereInput {
//!     origin: [0.0, 0.0, -5.0],
//!     direction: [0.0, 0.0, 2.0],
//!     center: [0.0, 0.0, 0.0],
//!     radius: 1.0,
//! };
//! // The ray meets z = -1 and z = 1 after 2 and 3 lengths of its direction.
//! assert_eq!(sphere_test(&input), Some([2.0, 3.0]));
//! ```

use serde::{Deserialize, Serialize};
use serde_json::Value;
use stepwise_core::edit::{Editor, Field, Number};
use stepwise_core::{
    AlgorithmSpec, DVec2, Edit, InputError, Listing, Meta, Milestone, Panel, Plot, Role, Scene,
    Series, StepInfo, VarValue, WorldRect,
};

use super::draw::{Row, Span, t_axis};
use super::{check_ray, t_text};
use crate::color::num;
use crate::trace::{Recorder, Snapshot, TraceStepper};
use crate::transform::check_components;
use crate::transform::vector::{add, dot, length, scale, text};

/// The registry entry.
pub struct RaySphere;

/// The largest radius accepted.
pub const MAX_RADIUS: f64 = 1000.0;

/// The smallest radius accepted.
pub const MIN_RADIUS: f64 = 1e-6;

/// A ray and a sphere.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphereInput {
    /// The ray's origin R_0.
    pub origin: [f64; 3],
    /// Its direction R_d (any length but 0); `t` counts lengths of it.
    pub direction: [f64; 3],
    /// The sphere's centre C.
    pub center: [f64; 3],
    /// Its radius r > 0.
    pub radius: f64,
}

/// Coordinates in the fields.
const COORDINATE: Number = Number::range(-100.0, 100.0).snap(0.1);
/// Radii in the fields.
const RADIUS: Number = Number::range(0.1, 100.0).snap(0.1);

impl Edit for SphereInput {
    fn edit(&mut self, e: &mut dyn Editor) {
        e.reals(
            &Field::new("origin", "origin R_0").key("o"),
            &mut self.origin,
            &COORDINATE,
        );
        e.reals(
            &Field::new("direction", "direction R_d").key("d"),
            &mut self.direction,
            &COORDINATE,
        );
        e.reals(
            &Field::new("center", "centre C").key("c"),
            &mut self.center,
            &COORDINATE,
        );
        e.real(
            &Field::new("radius", "radius r").key("r"),
            &mut self.radius,
            &RADIUS,
        );
    }
}

impl SphereInput {
    /// Checks the ray, the centre and that the radius is a positive number.
    pub fn validated(&self) -> Result<(), InputError> {
        check_ray(self.origin, self.direction)?;
        check_components("center", &self.center)?;
        if !self.radius.is_finite() {
            return Err(InputError::field("radius", "must be a finite number"));
        }
        if self.radius <= 0.0 {
            return Err(InputError::field(
                "radius",
                format!(
                    "{} is not positive: a sphere needs a radius r > 0",
                    num(self.radius)
                ),
            ));
        }
        if self.radius > MAX_RADIUS {
            return Err(InputError::field(
                "radius",
                format!(
                    "{} is larger than the allowed maximum {MAX_RADIUS}",
                    num(self.radius)
                ),
            ));
        }
        Ok(())
    }
}

/// The quadratic's coefficients a, b, c and its discriminant.
fn coefficients(input: &SphereInput) -> ([f64; 3], f64, f64, f64, f64) {
    let l = add(input.origin, scale(-1.0, input.center));
    let a = dot(input.direction, input.direction);
    let b = 2.0 * dot(input.direction, l);
    let c = dot(l, l) - input.radius * input.radius;
    (l, a, b, c, b * b - 4.0 * a * c)
}

/// The roots of a t² + b t + c = 0 for a discriminant `disc` ≥ 0, in order, without the
/// cancellation of `-b ± √Δ` when b² is much larger than 4ac; also `q`.
fn roots(a: f64, b: f64, c: f64, disc: f64) -> ([f64; 2], f64) {
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    if q == 0.0 {
        // b = 0 and Δ = 0: the double root -b / 2a = 0 (c / q would divide by zero).
        return ([0.0, 0.0], q);
    }
    let (first, second) = (q / a, c / q);
    (
        if first <= second {
            [first, second]
        } else {
            [second, first]
        },
        q,
    )
}

/// The ray-sphere test without the steps: `[t0, t1]` when the ray meets the sphere.
pub fn sphere_test(input: &SphereInput) -> Option<[f64; 2]> {
    let (_, a, b, c, disc) = coefficients(input);
    if disc < 0.0 {
        return None;
    }
    let ([t0, t1], _) = roots(a, b, c, disc);
    (t1 >= 0.0).then_some([t0, t1])
}

stepwise_core::listing! {
    /// The lines of the listing.
    pub enum Line {
        /// From the centre to the origin.
        Offset => "L = R_0 - C                       -- from the centre to the origin",
        /// The quadratic's t² coefficient.
        A => "a = R_d · R_d                     -- |R(t) - C|² = r² is a t² + b t + c = 0",
        /// Its t coefficient.
        B => "b = 2 R_d · L",
        /// Its constant.
        C => "c = L · L - r²                    -- < 0: the origin is inside",
        /// The discriminant.
        Disc => "Δ = b² - 4 a c",
        /// No real root.
        Miss => "if Δ < 0: return no hit           -- the line passes the sphere by",
        /// The roots.
        Roots => "q = -(b + sign(b) √Δ) / 2  (sign(0) = +1);  t0, t1 = q / a, c / q in order",
        /// Both behind.
        Behind => "if t1 < 0: return no hit          -- the sphere is behind the origin",
        /// The result.
        Hit => "return hit, [t0, t1]              -- t0 < 0: the origin is inside",
    }
}

/// The values known after a line.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereState {
    /// The input as given.
    pub input: SphereInput,
    /// L = R_0 - C.
    pub l: Option<[f64; 3]>,
    /// a, b, c as far as computed.
    pub abc: [Option<f64>; 3],
    /// Δ.
    pub disc: Option<f64>,
    /// q and the ordered roots.
    pub roots: Option<(f64, [f64; 2])>,
    /// The result once returned.
    pub result: Option<Option<[f64; 2]>>,
}

/// The result, written once at the end.
pub type Written = super::Interval;

fn opt(value: Option<f64>) -> String {
    value.map_or_else(|| "-".to_owned(), num)
}

impl Snapshot for SphereState {
    type Item = Written;

    fn vars(&self, info: StepInfo) -> StepInfo {
        let (t0, t1) = self.roots.map_or_else(
            || ("-".to_owned(), "-".to_owned()),
            |(_, [t0, t1])| (t_text(t0), t_text(t1)),
        );
        info.var("R_0", text(self.input.origin))
            .var("R_d", text(self.input.direction))
            .var("C", text(self.input.center))
            .var("r", self.input.radius)
            .var("L", self.l.map_or_else(|| "-".to_owned(), text))
            .var("a", opt(self.abc[0]))
            .var("b", opt(self.abc[1]))
            .var("c", opt(self.abc[2]))
            .var("Δ", opt(self.disc))
            .var("q", opt(self.roots.map(|(q, _)| q)))
            .var("t0", t0)
            .var("t1", t1)
            .var("result", VarValue::Text(super::result_text(self.result)))
    }

    fn scene(&self, _items: &[Written]) -> Scene {
        self.picture()
    }
}

/// Records the test line by line.
#[allow(
    clippy::too_many_lines,
    reason = "the listing's lines in order, each with its narration"
)]
pub fn run(input: &SphereInput) -> TraceStepper<SphereState> {
    let mut st = SphereState {
        input: input.clone(),
        l: None,
        abc: [None; 3],
        disc: None,
        roots: None,
        result: None,
    };
    let mut rec = Recorder::new(
        format!(
            "The ray R(t) = {} + t · {} against the sphere of centre {} and radius {}: a point \
             R(t) lies on the sphere when |R(t) - C|² = r², a quadratic in t.",
            text(input.origin),
            text(input.direction),
            text(input.center),
            num(input.radius)
        ),
        &st,
    );
    let (l, a, b, c, disc) = coefficients(input);
    st.l = Some(l);
    rec.line(
        Line::Offset,
        format!(
            "L = R_0 - C = {}: |R(t) - C|² = |L + t R_d|² = (R_d · R_d) t² + 2 (R_d · L) t + L · L.",
            text(l)
        ),
        &st,
    );
    st.abc[0] = Some(a);
    let unit = if (a - 1.0).abs() < 1e-12 {
        "R_d is a unit vector, so a = 1 and t measures distance".to_owned()
    } else {
        format!(
            "R_d has length {}, so t counts lengths of R_d, not distance",
            num(a.sqrt())
        )
    };
    rec.line(Line::A, format!("a = R_d · R_d = {}: {unit}.", num(a)), &st);
    st.abc[1] = Some(b);
    let heading = if b < 0.0 {
        "b < 0: the ray heads towards the centre"
    } else if b > 0.0 {
        "b > 0: the ray heads away from the centre"
    } else {
        "b = 0: the ray starts at its closest point to the centre"
    };
    rec.line(
        Line::B,
        format!("b = 2 R_d · L = {}: {heading}.", num(b)),
        &st,
    );
    st.abc[2] = Some(c);
    let side = if c < 0.0 {
        "c < 0: |L| < r, the origin is inside the sphere"
    } else if c > 0.0 {
        "c > 0: the origin is outside the sphere"
    } else {
        "c = 0: the origin lies on the sphere"
    };
    rec.line(
        Line::C,
        format!(
            "c = L · L - r² = {} - {} = {}: {side}.",
            num(dot(l, l)),
            num(input.radius * input.radius),
            num(c)
        ),
        &st,
    );
    st.disc = Some(disc);
    rec.line(
        Line::Disc,
        format!(
            "Δ = b² - 4 a c = {} - 4 · {} · {} = {}.",
            num(b * b),
            num(a),
            num(c),
            num(disc)
        ),
        &st,
    );
    let distance = closest_distance(input);
    if disc < 0.0 {
        st.result = Some(None);
        rec.write(
            Line::Miss,
            Milestone::Write,
            format!(
                "Δ = {} < 0: no real t, the line passes the sphere at distance {} > r = {}. No \
                 hit.",
                num(disc),
                num(distance),
                num(input.radius)
            ),
            &st,
            vec![None],
        );
        return rec.finish();
    }
    let touch = if disc == 0.0 {
        " Δ = 0: one double root, the line touches the sphere."
    } else {
        ""
    };
    rec.line(
        Line::Miss,
        format!(
            "Δ = {} ≥ 0: the line meets the sphere (it passes the centre at distance {} ≤ r).{touch}",
            num(disc),
            num(distance)
        ),
        &st,
    );
    let (ordered, q) = roots(a, b, c, disc);
    st.roots = Some((q, ordered));
    rec.line(
        Line::Roots,
        format!(
            "q = -(b + sign(b) √Δ) / 2 = {}; the roots q / a and c / q, in order: t0 = {}, t1 = \
             {}. The textbook (-b ± √Δ) / 2a gives the same roots, but when b² is far above 4ac \
             one of them subtracts nearly equal numbers and loses digits; q adds numbers of one \
             sign and never does.",
            num(q),
            t_text(ordered[0]),
            t_text(ordered[1])
        ),
        &st,
    );
    if ordered[1] < 0.0 {
        st.result = Some(None);
        rec.write(
            Line::Behind,
            Milestone::Write,
            format!(
                "t1 = {} < 0: both meetings lie behind the origin, where the ray does not go. \
                 No hit.",
                t_text(ordered[1])
            ),
            &st,
            vec![None],
        );
        return rec.finish();
    }
    rec.line(
        Line::Behind,
        format!(
            "t1 = {} ≥ 0: the ray reaches the sphere.",
            t_text(ordered[1])
        ),
        &st,
    );
    st.result = Some(Some(ordered));
    let inside = if ordered[0] < 0.0 {
        " t0 < 0: the origin is inside, so the ray only leaves the sphere, at t1."
    } else {
        ""
    };
    let at = |t: f64| text(add(input.origin, scale(t, input.direction)));
    rec.write(
        Line::Hit,
        Milestone::Write,
        format!(
            "Hit: the line through the ray enters the sphere at R(t0) = {} and leaves it at \
             R(t1) = {}.{inside}",
            at(ordered[0]),
            at(ordered[1])
        ),
        &st,
        vec![Some(ordered)],
    );
    rec.finish()
}

/// The distance from the centre to the ray's line.
fn closest_distance(input: &SphereInput) -> f64 {
    let l = add(input.center, scale(-1.0, input.origin));
    let d = input.direction;
    let along = dot(l, d) / dot(d, d);
    length(add(l, scale(-along, d)))
}

impl SphereState {
    /// The plane through the centre that holds the ray: the circle, the ray, its closest point
    /// to the centre and the chord; beside it the quadratic and the parameter axis.
    fn picture(&self) -> Scene {
        let input = &self.input;
        let d = input.direction;
        let d_length = length(d).max(1e-300);
        let u = scale(1.0 / d_length, d);
        let to_center = add(input.center, scale(-1.0, input.origin));
        let across = add(to_center, scale(-dot(to_center, u), u));
        let height = length(across);
        // In the plane: x along the ray from its origin, y towards the centre.
        let center = DVec2::new(dot(to_center, u), height);
        let r = input.radius;
        let reach = (center.x.abs() + r) * 1.25 + r;
        let view = WorldRect::from_corners(
            DVec2::new(-reach * 0.35, -r * 0.6 - 1.0),
            DVec2::new(reach, height + r * 1.3 + 1.0),
        );
        let mut scene = Scene::new(view).titled("the ray's plane through C");
        let circle: Vec<DVec2> = (0..=72)
            .map(|k| {
                let angle = f64::from(k) * std::f64::consts::TAU / 72.0;
                center + DVec2::new(angle.cos(), angle.sin()) * r
            })
            .collect();
        scene.push(stepwise_core::Shape::Polyline {
            points: circle,
            role: Role::Ideal,
            dashed: false,
        });
        scene.point(center, "C", Role::Ideal);
        scene.dashed(DVec2::new(view.min.x, 0.0), DVec2::ZERO, Role::Guide);
        // The ray as a line with a short arrow at its end (an arrow's head grows with its length).
        let end = DVec2::new(view.max.x * 0.97, 0.0);
        scene.segment(DVec2::ZERO, end, Role::Current);
        scene.push(stepwise_core::Shape::Arrow {
            from: end - DVec2::new(reach * 0.08, 0.0),
            to: end,
            role: Role::Current,
        });
        // R_0 + R_d is marked on the parameter axis (t = 1), where it does not crowd R_0.
        scene.point(DVec2::ZERO, "R_0", Role::Current);
        if self.disc.is_some() {
            // The distance from the centre to the line decides the discriminant's sign.
            let foot = DVec2::new(center.x, 0.0);
            scene.dashed(center, foot, Role::Candidate);
            // Left of the circle, in the label colour, where no line runs through it.
            scene.text(
                center - DVec2::new(r * 1.15, 0.0),
                format!("distance to the line {}", num(height)),
                stepwise_core::Anchor::Right,
                Role::Label,
            );
        }
        if let Some((_, [t0, t1])) = self.roots {
            let role = if t1 < 0.0 {
                Role::Negative
            } else {
                Role::Chosen
            };
            let (a, b) = (
                DVec2::new(t0 * d_length, 0.0),
                DVec2::new(t1 * d_length, 0.0),
            );
            // The part of the chord behind the origin is the line's, not the ray's: dashed.
            if t0 < 0.0 && t1 > 0.0 {
                scene.dashed(a, DVec2::ZERO, role);
                scene.segment(DVec2::ZERO, b, role);
            } else {
                scene.segment(a, b, role);
            }
            scene.point(a, "t0", role);
            scene.point(b, "t1", role);
        }
        scene.add_panel(Panel::Plot(self.quadratic_plot()));
        let span = match (self.result, self.roots) {
            (_, Some((_, [t0, t1]))) => Span::Between(t0, t1),
            (Some(None), None) => Span::Nothing,
            _ => Span::Unknown,
        };
        scene.add_panel(Panel::Scene(Box::new(t_axis(
            "t along the ray: inside the sphere",
            &[Row {
                label: "[t0, t1]".to_owned(),
                span,
                role: if matches!(self.result, Some(Some(_))) {
                    Role::Chosen
                } else {
                    Role::Current
                },
            }],
        ))));
        scene
    }

    /// f(t) = a t² + b t + c over the t of interest, with f = 0 marked.
    fn quadratic_plot(&self) -> Plot {
        let mut plot = Plot {
            title: "f(t) = a t² + b t + c (inside: f ≤ 0)".to_owned(),
            x_label: "t".to_owned(),
            y_label: "f(t)".to_owned(),
            series: Vec::new(),
        };
        let (Some(a), Some(b), Some(c)) = (self.abc[0], self.abc[1], self.abc[2]) else {
            return plot;
        };
        // Around the roots (or the vertex when there are none), so that the dip below f = 0
        // fills the plot instead of a corner of it.
        let vertex = -b / (2.0 * a);
        let (from, to) = if let Some((_, [t0, t1])) = self.roots {
            let margin = ((t1 - t0) * 0.6).max(0.5);
            ((t0 - margin).min(-0.1), t1 + margin)
        } else {
            let margin = vertex.abs().max(1.0) * 0.6;
            ((vertex - margin).min(-0.1), vertex + margin)
        };
        let points: Vec<[f64; 2]> = (0..=120)
            .map(|k| {
                let t = from + (to - from) * f64::from(k) / 120.0;
                [t, (a * t + b) * t + c]
            })
            .collect();
        plot.series.push(Series {
            name: "f(t)".to_owned(),
            points,
            role: Role::Current,
            filled: false,
            dashed: false,
        });
        plot.series.push(Series {
            name: "f = 0".to_owned(),
            points: vec![[from, 0.0], [to, 0.0]],
            role: Role::Guide,
            filled: false,
            dashed: true,
        });
        if let Some((_, [t0, t1])) = self.roots {
            plot.series.push(Series {
                name: "inside: t0 to t1".to_owned(),
                points: vec![[t0, 0.0], [t1, 0.0]],
                role: Role::Chosen,
                filled: false,
                dashed: false,
            });
        }
        plot
    }
}

impl AlgorithmSpec for RaySphere {
    type Input = SphereInput;
    type Stepper = TraceStepper<SphereState>;

    const META: Meta = Meta {
        id: "ray.sphere",
        title: "Ray and sphere: the quadratic",
        section: "10.1",
        chapter: crate::chapters::RAY_TRACING,
    };

    fn example_input() -> SphereInput {
        presets::all()[0].1.clone()
    }

    fn presets() -> Vec<(&'static str, SphereInput)> {
        presets::all()
    }

    fn listing(_input: &SphereInput) -> Listing {
        Line::LISTING
    }

    fn stepper(input: &SphereInput) -> Result<Self::Stepper, InputError> {
        input.validated()?;
        Ok(run(input))
    }

    fn output(_input: &SphereInput, items: &[Written]) -> Value {
        super::hit_output(items)
    }
}

/// The presets: a hit, a miss, a tangent, the origin inside, the sphere behind, and a ray that
/// starts just off the surface (as a reflected ray does), where the textbook formula loses the
/// small root's digits.
pub mod presets {
    use super::SphereInput;

    fn ray(origin: [f64; 3], direction: [f64; 3], center: [f64; 3], radius: f64) -> SphereInput {
        SphereInput {
            origin,
            direction,
            center,
            radius,
        }
    }

    /// Every preset with its name.
    pub fn all() -> Vec<(&'static str, SphereInput)> {
        vec![
            (
                "through the sphere",
                ray([0.0, 0.0, 0.0], [1.0, 0.25, 0.0], [6.0, 2.0, 0.0], 2.0),
            ),
            (
                "passing by: Δ < 0",
                ray([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [6.0, 3.0, 0.0], 2.0),
            ),
            (
                "touching: Δ = 0",
                ray([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [6.0, 2.0, 0.0], 2.0),
            ),
            (
                "the origin inside: t0 < 0",
                ray([5.0, 1.0, 0.0], [1.0, 0.5, 0.0], [6.0, 2.0, 0.0], 2.0),
            ),
            (
                "the sphere behind: t1 < 0",
                ray([10.0, 2.0, 0.0], [1.0, 0.0, 0.0], [6.0, 2.0, 0.0], 2.0),
            ),
            (
                "leaving the surface: b² far above 4ac",
                ray([0.0, 2.001, 0.0], [0.6, -0.8, 0.0], [0.0, 0.0, 0.0], 2.0),
            ),
        ]
    }
}
