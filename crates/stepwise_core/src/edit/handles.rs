//! The canvas editors: an input's drag handles, dragging one, and a click that picks a point.

use glam::DVec2;

use super::{Along, ChoiceOption, Edit, Editor, Field, Lines, Number, Place, Polygons};

/// A drag handle on the canvas.
#[derive(Debug, Clone, PartialEq)]
pub struct Handle {
    /// What it sets, shown beside it (`from`, `radius`, `A`, ...).
    pub name: String,
    /// Where it is, in the world coordinates of its panel.
    pub at: DVec2,
    /// The scene panel it sits on (0: the main one).
    pub panel: usize,
}

/// The name of vertex `index` of a [`Place::Vertices`] field: `A, B, ...` without a prefix,
/// `C1, C2, ...` with one.
pub fn vertex_name(prefix: &str, index: usize) -> String {
    if prefix.is_empty() {
        let letter = char::from(b'A' + (index % 26) as u8);
        if index < 26 {
            letter.to_string()
        } else {
            format!("{letter}{}", index / 26)
        }
    } else {
        format!("{prefix}{}", index + 1)
    }
}

/// Most vertex handles shown for one polygon: enough to edit by hand, few enough to see the
/// picture.
pub const MAX_VERTEX_HANDLES: usize = 26;

/// Visits the handles of an input in order: gets each handle's name and position and returns
/// where to move it, if anywhere.
trait HandleVisitor {
    fn handle(&mut self, field: &Field, name: String, at: DVec2) -> Option<DVec2>;
}

fn visit_integers(
    visitor: &mut impl HandleVisitor,
    field: &Field,
    values: &mut [i64],
    number: &Number,
) {
    let mut reals: Vec<f64> = values.iter().map(|v| *v as f64).collect();
    if visit_reals(visitor, field, &mut reals, number) {
        for (value, real) in values.iter_mut().zip(reals) {
            *value = real.round() as i64;
        }
    }
}

/// Returns whether a value moved.
fn visit_reals(
    visitor: &mut impl HandleVisitor,
    field: &Field,
    values: &mut [f64],
    number: &Number,
) -> bool {
    let Some(place) = field.handle else {
        return false;
    };
    let snap = |v: f64| number.snapped(v);
    match place {
        Place::Point { x, y, scale } => {
            let (Some(&vx), Some(&vy)) = (values.get(x), values.get(y)) else {
                return false;
            };
            let at = DVec2::new(vx, vy) * scale;
            if let Some(world) = visitor.handle(field, field.label.to_owned(), at) {
                values[x] = snap(world.x / scale);
                values[y] = snap(world.y / scale);
                return true;
            }
        }
        Place::Plan { x, z } => {
            let (Some(&vx), Some(&vz)) = (values.get(x), values.get(z)) else {
                return false;
            };
            if let Some(world) = visitor.handle(field, field.label.to_owned(), DVec2::new(vx, -vz))
            {
                values[x] = snap(world.x);
                values[z] = snap(-world.y);
                return true;
            }
        }
        Place::Length { origin, along } => {
            let Some(&length) = values.first() else {
                return false;
            };
            let at = match along {
                Along::X => origin + DVec2::new(length, 0.0),
                Along::Y => origin + DVec2::new(0.0, length),
            };
            if let Some(world) = visitor.handle(field, field.label.to_owned(), at) {
                values[0] = snap(match along {
                    Along::X => (world.x - origin.x).abs(),
                    Along::Y => (world.y - origin.y).abs(),
                });
                return true;
            }
        }
        Place::Rect => {
            if values.len() != 4 {
                return false;
            }
            let gap = if number.snap > 0.0 { number.snap } else { 1e-3 };
            let low = DVec2::new(values[0], values[1]);
            if let Some(world) = visitor.handle(field, format!("{} min", field.label), low) {
                values[0] = snap(world.x).min(values[2] - gap);
                values[1] = snap(world.y).min(values[3] - gap);
                return true;
            }
            let high = DVec2::new(values[2], values[3]);
            if let Some(world) = visitor.handle(field, format!("{} max", field.label), high) {
                values[2] = snap(world.x).max(values[0] + gap);
                values[3] = snap(world.y).max(values[1] + gap);
                return true;
            }
        }
        Place::Vertices { .. } => {}
    }
    false
}

fn visit_polygons(
    visitor: &mut impl HandleVisitor,
    field: &Field,
    polygons: &mut Polygons,
    number: &Number,
) {
    let Some(Place::Vertices { prefix }) = field.handle else {
        return;
    };
    let Some(first) = polygons.polygons.first_mut() else {
        return;
    };
    for (index, vertex) in first.iter_mut().take(MAX_VERTEX_HANDLES).enumerate() {
        let at = DVec2::new(vertex[0], vertex[1]);
        if let Some(world) = visitor.handle(field, vertex_name(prefix, index), at) {
            vertex[0] = number.snapped(world.x);
            vertex[1] = number.snapped(world.y);
            return;
        }
    }
}

/// Implements [`Editor`] for a handle visitor: only fields with a [`Place`] matter.
macro_rules! handle_editor {
    ($type:ty) => {
        impl Editor for $type {
            fn integers(&mut self, field: &Field, values: &mut [i64], number: &Number) {
                visit_integers(self, field, values, number);
            }
            fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number) {
                visit_reals(self, field, values, number);
            }
            fn real_list(
                &mut self,
                field: &Field,
                values: &mut Vec<f64>,
                _: (usize, usize),
                number: &Number,
            ) {
                visit_reals(self, field, values, number);
            }
            fn choice(&mut self, _: &Field, _: &mut usize, _: &[ChoiceOption]) {}
            fn flag(&mut self, _: &Field, _: &mut bool) {}
            fn polygons(&mut self, field: &Field, polygons: &mut Polygons, number: &Number) {
                visit_polygons(self, field, polygons, number);
            }
            fn optional(&mut self, _: &Field, present: &mut bool) -> bool {
                *present
            }
            fn lines(&mut self, _: &Field, _: &mut dyn Lines) {}
        }
    };
}

/// Collects an input's drag handles.
#[derive(Debug, Default)]
pub struct Handles {
    /// The handles, in field order.
    pub handles: Vec<Handle>,
}

impl Handles {
    /// The handles of `input`.
    pub fn of(input: &mut dyn Edit) -> Vec<Handle> {
        let mut handles = Self::default();
        input.edit(&mut handles);
        handles.handles
    }
}

impl HandleVisitor for Handles {
    fn handle(&mut self, field: &Field, name: String, at: DVec2) -> Option<DVec2> {
        self.handles.push(Handle {
            name,
            at,
            panel: field.panel,
        });
        None
    }
}

handle_editor!(Handles);

/// Moves handle `index` (as [`Handles`] numbers them) to `world`, snapped.
#[derive(Debug)]
pub struct Drag {
    index: usize,
    seen: usize,
    world: DVec2,
}

impl Drag {
    /// Drags handle `index` of `input` to `world`.
    pub fn apply(input: &mut dyn Edit, index: usize, world: DVec2) {
        input.edit(&mut Self {
            index,
            seen: 0,
            world,
        });
    }
}

impl HandleVisitor for Drag {
    fn handle(&mut self, _: &Field, _: String, _: DVec2) -> Option<DVec2> {
        self.seen += 1;
        (self.seen == self.index + 1).then_some(self.world)
    }
}

handle_editor!(Drag);

/// Sets the field marked [`Field::picked_by_click`] to a clicked point.
#[derive(Debug)]
pub struct Click {
    world: DVec2,
    /// Whether some field took the click.
    pub taken: bool,
}

impl Click {
    /// Applies a click at `world` to `input`; returns whether a field took it.
    pub fn apply(input: &mut dyn Edit, world: DVec2) -> bool {
        let mut click = Self {
            world,
            taken: false,
        };
        input.edit(&mut click);
        click.taken
    }
}

impl Editor for Click {
    fn integers(&mut self, _: &Field, _: &mut [i64], _: &Number) {}
    fn reals(&mut self, field: &Field, values: &mut [f64], number: &Number) {
        if !field.picked_by_click || self.taken {
            return;
        }
        if let Some(Place::Point { x, y, scale }) = field.handle
            && x < values.len()
            && y < values.len()
        {
            values[x] = number.snapped(self.world.x / scale);
            values[y] = number.snapped(self.world.y / scale);
            self.taken = true;
        }
    }
    fn real_list(&mut self, _: &Field, _: &mut Vec<f64>, _: (usize, usize), _: &Number) {}
    fn choice(&mut self, _: &Field, _: &mut usize, _: &[ChoiceOption]) {}
    fn flag(&mut self, _: &Field, _: &mut bool) {}
    fn polygons(&mut self, _: &Field, _: &mut Polygons, _: &Number) {}
    fn optional(&mut self, field: &Field, present: &mut bool) -> bool {
        // A click may fill an absent point.
        if field.picked_by_click && !self.taken {
            *present = true;
        }
        *present
    }
    fn lines(&mut self, _: &Field, _: &mut dyn Lines) {}
}
