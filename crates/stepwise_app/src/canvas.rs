//! The egui painter backend for scenes, with pan, zoom and drag handles.

use egui::{
    Align2, Color32, FontId, Pos2, Rect, Sense, Shape as EguiShape, Stroke, Ui, Vec2, pos2, vec2,
};
use stepwise_core::{DVec2, Image, Orbit, Palette, Rgba, Role, Scene, Shape, WorldRect};

use stepwise_core::edit::Handle;

/// Below this zoom (points per cell) cells sit without gaps, and large sets of them are drawn
/// as a texture.
const CELL_TEXTURE_ZOOM: f32 = 12.0;

/// Fewest cells drawn as a texture rather than one rectangle each.
const CELL_TEXTURE_MIN: usize = 4096;

/// Largest texture side for cells; sets spread wider (a million-pixel line) are drawn cell by cell,
/// culled to the screen.
const CELL_TEXTURE_SIDE: i64 = 4096;

/// How far (points) the pointer must travel from the press before a handle moves: a click, or a
/// double-click meant to fit the view, never edits.
const DRAG_THRESHOLD: f32 = 4.0;

/// Points per world unit a fit may choose. Below the least, a million-pixel line would be drawn
/// cell by cell across the whole screen (see `CELL_TEXTURE_SIDE`).
const FIT_RANGE: std::ops::RangeInclusive<f32> = 0.05..=200.0;

/// How far the wheel and pinch zoom out from the fitted view: until the scene is a quarter of it,
/// not to a dot.
const ZOOM_OUT_FROM_FIT: f32 = 4.0;

/// How far they zoom in: to 200 points per unit, or 8 times the fitted view when that is closer.
const ZOOM_IN_POINTS: f32 = 200.0;
const ZOOM_IN_FROM_FIT: f32 = 8.0;

/// How close (points) to the canvas's edge what the algorithm is at may come before the view
/// follows it.
const FOLLOW_MARGIN: f32 = 24.0;

/// What the user did on the canvas this frame.
#[derive(Debug, Default)]
pub struct CanvasResponse {
    /// A handle dragged to a world position.
    pub dragged: Option<(usize, DVec2)>,
    /// The world position under the pointer.
    pub hovered: Option<DVec2>,
    /// A click on the background (not a drag, not on a handle), in world coordinates.
    pub clicked: Option<DVec2>,
}

/// Pan and zoom of one panel's canvas.
pub struct Canvas {
    /// World point at the centre of the canvas.
    pub center: DVec2,
    /// Points per world unit (one pixel cell).
    pub zoom: f32,
    /// Set until the first fit, and again when the view should refit (another algorithm).
    pub needs_fit: bool,
    /// The zoom of the last fit, which bounds zooming.
    fitted_zoom: f32,
    /// Where the current step's position was last frame (the "current" shapes' centre): the view
    /// follows it when it moves out of sight, not when the user pans away from it.
    followed: Option<DVec2>,
    /// The canvas size of the last fit, while the user has not panned or zoomed since: the view then
    /// refits when the canvas changes size (a window resize, presenter mode, a panel toggled).
    fitted_size: Option<Vec2>,
    /// The direction a scene in space is seen from, once the user has turned it (the scene's own
    /// until then); kept while stepping so the view stays where the lecturer put it.
    pub orbit: Option<Orbit>,
    /// The textures of the scene's images and large cell sets, in the order they appear: one is
    /// uploaded again only when what it shows changes.
    textures: Vec<HeldTexture>,
    /// The handle being dragged: its index, where the press was and where the handle was then.
    drag: Option<(usize, Pos2, DVec2)>,
    /// Where each handle was drawn in the last frame (its index among all handles), for tests and
    /// automation.
    pub handle_screens: Vec<(usize, Pos2)>,
}

/// A texture with what identifies its content.
struct HeldTexture {
    key: u64,
    bounds: WorldRect,
    handle: egui::TextureHandle,
}

impl Default for Canvas {
    fn default() -> Self {
        Self {
            center: DVec2::ZERO,
            zoom: 24.0,
            needs_fit: true,
            fitted_zoom: 24.0,
            followed: None,
            fitted_size: None,
            orbit: None,
            textures: Vec::new(),
            drag: None,
            handle_screens: Vec::new(),
        }
    }
}

impl std::fmt::Debug for Canvas {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Canvas")
            .field("center", &self.center)
            .field("zoom", &self.zoom)
            .field("orbit", &self.orbit)
            .finish_non_exhaustive()
    }
}

fn color(rgba: Rgba) -> Color32 {
    Color32::from_rgba_unmultiplied(rgba[0], rgba[1], rgba[2], rgba[3])
}

impl Canvas {
    /// Shows `view` whole in `rect`.
    pub fn fit(&mut self, view: WorldRect, rect: Rect) {
        let size = view.size().max(DVec2::splat(1.0));
        let zoom_x = f64::from(rect.width()) / size.x;
        let zoom_y = f64::from(rect.height()) / size.y;
        self.zoom = (zoom_x.min(zoom_y) as f32 * 0.95).clamp(*FIT_RANGE.start(), *FIT_RANGE.end());
        self.fitted_zoom = self.zoom;
        self.center = (view.min + view.max) * 0.5;
        self.needs_fit = false;
        self.fitted_size = Some(rect.size());
    }

    /// The zooms the wheel and pinch may reach, relative to the fitted view.
    fn zoom_bounds(&self) -> (f32, f32) {
        let least = (self.fitted_zoom / ZOOM_OUT_FROM_FIT).max(*FIT_RANGE.start());
        let most = (self.fitted_zoom * ZOOM_IN_FROM_FIT).max(ZOOM_IN_POINTS);
        (least.min(self.fitted_zoom), most)
    }

    /// Moves the view to what the algorithm is at when that moved since the last frame and is now
    /// out of sight (playing or stepping through a line longer than the screen).
    fn follow(&mut self, rect: Rect, scene: &Scene) {
        let focus = current_focus(scene);
        if focus == self.followed {
            return;
        }
        self.followed = focus;
        if let Some(focus) = focus
            && !rect
                .shrink(FOLLOW_MARGIN)
                .contains(self.to_screen(rect, focus))
        {
            self.center = focus;
        }
    }

    fn to_screen(&self, rect: Rect, world: DVec2) -> Pos2 {
        let offset = (world - self.center) * f64::from(self.zoom);
        rect.center() + vec2(offset.x as f32, -offset.y as f32)
    }

    fn to_world(&self, rect: Rect, screen: Pos2) -> DVec2 {
        let offset = screen - rect.center();
        self.center + DVec2::new(f64::from(offset.x), -f64::from(offset.y)) / f64::from(self.zoom)
    }

    /// Pans, turns (scenes in space) and zooms for the pointer's drags, wheel and pinch.
    fn navigate(
        &mut self,
        ui: &Ui,
        rect: Rect,
        background: &egui::Response,
        scene_orbit: Option<Orbit>,
        out: &mut CanvasResponse,
    ) {
        if background.dragged() && out.dragged.is_none() {
            let delta = background.drag_delta();
            let pan = ui.input(|i| i.modifiers.shift)
                || background.dragged_by(egui::PointerButton::Secondary);
            if let (Some(base), false) = (scene_orbit, pan) {
                // Dragging turns a scene in space; about 180 degrees per 300 points.
                let orbit = self.orbit.unwrap_or(base);
                self.orbit =
                    Some(orbit.turned(f64::from(delta.x) * 0.0105, f64::from(delta.y) * 0.0105));
            } else {
                self.center -=
                    DVec2::new(f64::from(delta.x), -f64::from(delta.y)) / f64::from(self.zoom);
            }
        }
        if let Some(pointer) = background.hover_pos() {
            out.hovered = Some(self.to_world(rect, pointer));
            let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
            let factor = pinch * (scroll * 0.0025).exp();
            if (factor - 1.0).abs() > 1e-4 {
                // Zoom about the pointer: the world point under it stays put.
                let before = self.to_world(rect, pointer);
                let (least, most) = self.zoom_bounds();
                self.zoom = (self.zoom * factor).clamp(least, most);
                let after = self.to_world(rect, pointer);
                self.center += before - after;
                self.fitted_size = None;
            }
        }
    }

    /// Uploads the textures the scene's shapes need that changed since the last frame: every
    /// image, and large sets of cells seen small (a filled 256 x 256 buffer), which cost one quad
    /// instead of one rectangle per cell. Returns, per shape, the texture to draw it with and the
    /// world rectangle it covers.
    fn textures(
        &mut self,
        ctx: &egui::Context,
        scene: &Scene,
        palette: Palette,
    ) -> Vec<Option<(egui::TextureId, WorldRect)>> {
        let theme = u64::from(u32::from_le_bytes(palette.background));
        let mut out = Vec::with_capacity(scene.shapes.len());
        let mut used = 0;
        for shape in &scene.shapes {
            // What identifies the texture's content, and how to make it when it changed. Cells
            // are known by where their list lives: the shown scene is kept while its step is.
            let key = match shape {
                Shape::Image(image) => image.revision ^ theme,
                Shape::Cells { cells, role }
                    if self.zoom < CELL_TEXTURE_ZOOM && cells.len() >= CELL_TEXTURE_MIN =>
                {
                    (cells.as_ptr() as u64)
                        ^ ((cells.len() as u64) << 20)
                        ^ (u64::from(role.index()) << 50)
                        ^ theme
                }
                _ => {
                    out.push(None);
                    continue;
                }
            };
            if let Some(held) = self.textures.get(used)
                && held.key == key
            {
                out.push(Some((held.handle.id(), held.bounds)));
                used += 1;
                continue;
            }
            let made = match shape {
                Shape::Image(image) => Some(image.clone()),
                Shape::Cells { cells, role } => cells_image(cells, *role),
                _ => None,
            };
            let Some(image) = made else {
                out.push(None);
                continue;
            };
            let bytes: Vec<u8> = image
                .rows_from_top(&palette)
                .into_iter()
                .flatten()
                .collect();
            let pixels =
                egui::ColorImage::from_rgba_unmultiplied([image.width, image.height], &bytes);
            let bounds = image.bounds();
            if let Some(held) = self.textures.get_mut(used) {
                held.handle.set(pixels, egui::TextureOptions::NEAREST);
                held.key = key;
                held.bounds = bounds;
            } else {
                let name = format!("scene-texture-{used}");
                let handle = ctx.load_texture(name, pixels, egui::TextureOptions::NEAREST);
                self.textures.push(HeldTexture {
                    key,
                    bounds,
                    handle,
                });
            }
            out.push(Some((self.textures[used].handle.id(), bounds)));
            used += 1;
        }
        self.textures.truncate(used);
        out
    }

    /// The handles' interaction: which one the pointer is on, and the drag of one (reported in
    /// `out` once the pointer has travelled past the threshold).
    fn handles_ui(
        &mut self,
        ui: &Ui,
        rect: Rect,
        handles: &[(usize, &Handle)],
        handle_radius: f32,
        out: &mut CanvasResponse,
    ) -> Option<usize> {
        let mut handle_hovered = None;
        self.handle_screens.clear();
        for &(index, handle) in handles {
            let at = self.to_screen(rect, handle.at);
            self.handle_screens.push((index, at));
            let hit = Rect::from_center_size(at, Vec2::splat(handle_radius * 2.6));
            let response = ui
                .interact(hit, ui.id().with(("handle", index)), Sense::drag())
                .on_hover_cursor(egui::CursorIcon::Grab);
            if response.hovered() || response.dragged() {
                handle_hovered = Some(index);
            }
            if response.drag_started() {
                let press = ui.input(|i| i.pointer.press_origin()).unwrap_or(at);
                self.drag = Some((index, press, handle.at));
            }
            // The handle follows the pointer's travel from the press, once it is more than a
            // click's jitter: pressing off its centre does not make it jump.
            if response.dragged()
                && let (Some(pointer), Some((held, press, start))) =
                    (response.interact_pointer_pos(), self.drag)
                && held == index
                && (pointer - press).length() >= DRAG_THRESHOLD
            {
                let moved = self.to_world(rect, pointer) - self.to_world(rect, press);
                out.dragged = Some((index, start + moved));
            }
            if response.drag_stopped() {
                self.drag = None;
            }
        }
        handle_hovered
    }

    /// Draws `scene` (one panel) filling the available space, with `handles` to drag, each with
    /// its index among all of the input's handles.
    pub fn canvas_ui(
        &mut self,
        ui: &mut Ui,
        scene: &Scene,
        handles: &[(usize, &Handle)],
        palette: Palette,
        stroke_scale: f32,
    ) -> CanvasResponse {
        let scene_orbit = scene.space.as_ref().map(|space| space.orbit);
        let flat = scene.flattened(self.orbit);
        let scene: &Scene = &flat;
        let (rect, background) =
            ui.allocate_exact_size(ui.available_size(), Sense::click_and_drag());
        let resized = self
            .fitted_size
            .is_some_and(|size| (size - rect.size()).length() > 1.0);
        if background.double_clicked() {
            self.orbit = None;
        }
        if self.needs_fit || resized || background.double_clicked() {
            self.fit(scene.view, rect);
        }
        self.follow(rect, scene);
        let mut out = CanvasResponse::default();

        // Handles sit on top of the background, so they take the drag when the pointer is on them.
        let handle_radius = 9.0 * stroke_scale.sqrt();
        let handle_hovered = self.handles_ui(ui, rect, handles, handle_radius, &mut out);

        self.navigate(ui, rect, &background, scene_orbit, &mut out);
        if background.clicked()
            && out.dragged.is_none()
            && let Some(pointer) = background.interact_pointer_pos()
        {
            out.clicked = Some(self.to_world(rect, pointer));
        }

        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, color(palette.background));
        let textures = self.textures(ui.ctx(), scene, palette);
        let mut draw = Draw {
            canvas: self,
            rect,
            painter: &painter,
            palette,
            stroke_scale,
            font: FontId::monospace(14.0),
        };
        for (shape, texture) in scene.shapes.iter().zip(textures) {
            match texture {
                Some((texture, bounds)) => draw.texture(bounds, texture),
                None => draw.shape(shape),
            }
        }
        draw.labels(scene);
        if !scene.title.is_empty() {
            backed_text(
                &painter,
                rect,
                (rect.left_top() + vec2(8.0, 6.0), Align2::LEFT_TOP),
                &scene.title,
                FontId::proportional(16.0),
                (color(palette.label), color(palette.background)),
            );
        }
        for &(index, handle) in handles {
            let at = self.to_screen(rect, handle.at);
            let active = handle_hovered == Some(index);
            handle_ui(&painter, at, &handle.name, active, palette, stroke_scale);
        }
        if scene_orbit.is_some() {
            painter.text(
                rect.left_bottom() + vec2(8.0, -6.0),
                Align2::LEFT_BOTTOM,
                "drag to turn \u{b7} shift-drag to pan \u{b7} double-click to reset",
                FontId::proportional(13.0),
                color(palette.guide),
            );
        } else if let Some(world) = out.hovered {
            let text = scene
                .readout
                .as_ref()
                .map_or_else(|| pointer_text(scene, world), |readout| readout.text(world));
            backed_text(
                &painter,
                rect,
                (rect.right_bottom() - vec2(8.0, 6.0), Align2::RIGHT_BOTTOM),
                &text,
                FontId::monospace(13.0),
                (color(palette.label), color(palette.background)),
            );
        }
        out
    }
}

/// Text on a backdrop of the background colour, kept inside the panel's `rect` (shifted right when
/// it would start left of it): a title or a readout stays readable over a dark image, and a long
/// readout in a narrow panel keeps its beginning.
fn backed_text(
    painter: &egui::Painter,
    rect: Rect,
    (at, align): (Pos2, Align2),
    text: &str,
    font: FontId,
    (ink, backdrop): (Color32, Color32),
) {
    let galley = painter.layout_no_wrap(text.to_owned(), font, ink);
    let mut placed = align.anchor_size(at, galley.size());
    let shift = (rect.left() + 4.0 - placed.left()).max(0.0);
    placed = placed.translate(vec2(shift, 0.0));
    painter.rect_filled(placed.expand(3.0), 3.0, backdrop.gamma_multiply(0.85));
    painter.galley(placed.left_top(), galley, ink);
}

/// A drag handle: a ring with its name, thicker while the pointer is on it.
fn handle_ui(
    painter: &egui::Painter,
    at: Pos2,
    name: &str,
    active: bool,
    palette: Palette,
    stroke_scale: f32,
) {
    let radius = 9.0 * stroke_scale.sqrt();
    let ring = color(palette.midpoint);
    painter.circle_stroke(
        at,
        radius,
        Stroke::new(if active { 3.5 } else { 2.0 } * stroke_scale, ring),
    );
    painter.text(
        at + vec2(radius + 4.0, radius + 2.0),
        Align2::LEFT_TOP,
        name,
        FontId::proportional(13.0),
        ring,
    );
}

/// Cells as an image of their bounding box, when that is small enough to be a texture.
fn cells_image(cells: &[[i64; 2]], role: Role) -> Option<Image> {
    let (mut lo, mut hi) = ([i64::MAX; 2], [i64::MIN; 2]);
    for cell in cells {
        for axis in 0..2 {
            lo[axis] = lo[axis].min(cell[axis]);
            hi[axis] = hi[axis].max(cell[axis]);
        }
    }
    let (width, height) = (hi[0] - lo[0] + 1, hi[1] - lo[1] + 1);
    if width > CELL_TEXTURE_SIDE || height > CELL_TEXTURE_SIDE {
        return None;
    }
    let (width, height) = (width as usize, height as usize);
    let mut roles = vec![None; width * height];
    for cell in cells {
        roles[(cell[1] - lo[1]) as usize * width + (cell[0] - lo[0]) as usize] = Some(role);
    }
    let origin = DVec2::new(lo[0] as f64, lo[1] as f64);
    Some(Image::new(
        origin,
        width,
        height,
        stepwise_core::Pixels::Roles(roles),
    ))
}

/// The pointer's position as text: the pixel of an image under it, else whole world coordinates
/// (never `-0`).
/// The centre of the shapes marking where the algorithm is (its current pixel or point).
fn current_focus(scene: &Scene) -> Option<DVec2> {
    let mut bounds: Option<(DVec2, DVec2)> = None;
    let mut add = |p: DVec2| {
        bounds = Some(bounds.map_or((p, p), |(lo, hi)| (lo.min(p), hi.max(p))));
    };
    for shape in &scene.shapes {
        match shape {
            Shape::Cells {
                cells,
                role: Role::Current,
            } => {
                for [x, y] in cells {
                    add(DVec2::new(*x as f64, *y as f64));
                }
            }
            Shape::Point {
                at,
                role: Role::Current,
                ..
            } => add(*at),
            _ => {}
        }
    }
    bounds.map(|(lo, hi)| (lo + hi) * 0.5)
}

fn pointer_text(scene: &Scene, world: DVec2) -> String {
    let whole = |v: f64| {
        let v = v.round();
        if v == 0.0 { 0.0 } else { v }
    };
    let image = scene.shapes.iter().rev().find_map(|shape| match shape {
        Shape::Image(image) => image.pixel_at(world),
        _ => None,
    });
    match image {
        Some([x, y]) => format!("pixel ({x}, {y})"),
        None => format!("({}, {})", whole(world.x), whole(world.y)),
    }
}

/// Draws scene shapes in screen space.
struct Draw<'a> {
    canvas: &'a Canvas,
    rect: Rect,
    painter: &'a egui::Painter,
    palette: Palette,
    stroke_scale: f32,
    font: FontId,
}

impl Draw<'_> {
    fn screen(&self, world: DVec2) -> Pos2 {
        self.canvas.to_screen(self.rect, world)
    }

    /// A texture stretched over a world rectangle, pixels kept crisp.
    fn texture(&self, bounds: WorldRect, texture: egui::TextureId) {
        let rect = Rect::from_two_pos(self.screen(bounds.min), self.screen(bounds.max));
        let uv = Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0));
        self.painter.image(texture, rect, uv, Color32::WHITE);
    }

    fn stroke(&self, role: Role, width: f32) -> Stroke {
        Stroke::new(width * self.stroke_scale, color(self.palette.color(role)))
    }

    /// The integer range of cells visible along both axes, clipped to `min..=max`.
    fn visible_cells(&self, min: [i64; 2], max: [i64; 2]) -> ([i64; 2], [i64; 2]) {
        let a = self.canvas.to_world(self.rect, self.rect.left_bottom());
        let b = self.canvas.to_world(self.rect, self.rect.right_top());
        let lo = [
            (a.x.floor() as i64).max(min[0]),
            (a.y.floor() as i64).max(min[1]),
        ];
        let hi = [
            (b.x.ceil() as i64).min(max[0]),
            (b.y.ceil() as i64).min(max[1]),
        ];
        (lo, hi)
    }

    fn shape(&mut self, shape: &Shape) {
        let zoom = self.canvas.zoom;
        match shape {
            Shape::Grid { min, max } => self.grid(*min, *max),
            Shape::Cells { cells, role } => self.cells(cells, *role),
            Shape::Segment {
                from,
                to,
                role,
                dashed,
            } => {
                let points = [self.screen(*from), self.screen(*to)];
                let stroke = self.stroke(*role, 2.0);
                if *dashed {
                    self.painter.extend(EguiShape::dashed_line(
                        &points,
                        stroke,
                        6.0 * self.stroke_scale,
                        5.0,
                    ));
                } else {
                    self.painter.line_segment(points, stroke);
                }
            }
            Shape::Ellipse {
                center,
                radii,
                role,
            } => {
                let radius = vec2(radii.x as f32 * zoom, radii.y as f32 * zoom);
                let stroke = self.stroke(*role, 2.0);
                if radius.x < 0.5 || radius.y < 0.5 {
                    self.painter.line_segment(
                        [self.screen(*center - *radii), self.screen(*center + *radii)],
                        stroke,
                    );
                } else {
                    self.painter.add(EguiShape::ellipse_stroke(
                        self.screen(*center),
                        radius,
                        stroke,
                    ));
                }
            }
            Shape::Point { at, role, .. } => self.point(*at, *role),
            Shape::Arrow { from, to, role } => {
                let origin = self.screen(*from);
                self.painter
                    .arrow(origin, self.screen(*to) - origin, self.stroke(*role, 1.5));
            }
            Shape::Polygon { points, role } => self.polygon(points, *role),
            // Images are drawn from their texture (see `canvas_ui`); texts with the points' names
            // once the shapes are (see `Draw::labels`).
            Shape::Image(_) | Shape::Text { .. } => {}
            Shape::Polyline {
                points,
                role,
                dashed,
            } => {
                let points: Vec<Pos2> = points.iter().map(|p| self.screen(*p)).collect();
                let stroke = self.stroke(*role, 2.0);
                if *dashed {
                    self.painter.extend(EguiShape::dashed_line(
                        &points,
                        stroke,
                        6.0 * self.stroke_scale,
                        5.0,
                    ));
                } else {
                    self.painter.add(EguiShape::line(points, stroke));
                }
            }
        }
    }

    /// A translucent fill and an outline. egui fills only convex paths, so the fill is a mesh of
    /// triangles (`fill::fill_triangles`; clipped polygons are often concave).
    fn polygon(&self, points: &[DVec2], role: Role) {
        let rgba = self.palette.color(role);
        let screen: Vec<Pos2> = points.iter().map(|p| self.screen(*p)).collect();
        let fill = Color32::from_rgba_unmultiplied(rgba[0], rgba[1], rgba[2], role.fill_alpha());
        let (vertices, triangles) = crate::fill::fill_triangles(&screen);
        let mut mesh = egui::Mesh::default();
        for p in vertices {
            mesh.colored_vertex(p, fill);
        }
        mesh.indices = triangles;
        self.painter.add(EguiShape::mesh(mesh));
        // A polygon seen edge-on (a wall in a top view) has no area: egui's closed path then
        // draws nothing. A sliver (a face of a sphere at its silhouette) has corners so sharp that
        // the path's mitred joins become long spikes. Both have their edges drawn one by one.
        let twice_area: f32 = screen
            .iter()
            .zip(screen.iter().cycle().skip(1))
            .map(|(a, b)| a.x * b.y - b.x * a.y)
            .sum();
        let stroke = self.stroke(role, 2.0);
        if twice_area.abs() < 2.0 || has_sharp_corner(&screen) {
            for (a, b) in screen.iter().zip(screen.iter().cycle().skip(1)) {
                self.painter.line_segment([*a, *b], stroke);
            }
        } else {
            self.painter.add(EguiShape::closed_line(screen, stroke));
        }
    }

    fn cells(&self, cells: &[[i64; 2]], role: Role) {
        let zoom = self.canvas.zoom;
        let fill = color(self.palette.color(role));
        let inset = if zoom >= 12.0 { 1.0 } else { 0.0 };
        let half = (zoom / 2.0 - inset).max(0.5);
        // Only cells on screen are drawn (a long line has a million of them), all in one mesh:
        // a shape per cell costs egui's tessellator ten times as much.
        let cull = self.rect.expand(zoom);
        let mut mesh = egui::Mesh::default();
        for &[x, y] in cells {
            let center = self.screen(DVec2::new(x as f64, y as f64));
            if cull.contains(center) {
                mesh.add_colored_rect(
                    Rect::from_center_size(center, Vec2::splat(half * 2.0)),
                    fill,
                );
            }
        }
        if !mesh.is_empty() {
            self.painter.add(EguiShape::mesh(mesh));
        }
    }

    /// A point's dot; its name is drawn with the other labels (see `Draw::labels`).
    fn point(&self, at: DVec2, role: Role) {
        let zoom = self.canvas.zoom;
        let center = self.screen(at);
        let rgba = self.palette.color(role);
        self.painter.circle_filled(
            center,
            (zoom * 0.14).clamp(3.0, 7.0) * self.stroke_scale.sqrt(),
            color(rgba),
        );
    }

    /// The points' names and the scene's texts, placed so that none overlaps another or leaves
    /// the panel (the exports place them the same way).
    fn labels(&self, scene: &Scene) {
        let to_screen = |world: DVec2| {
            let at = self.screen(world);
            DVec2::new(f64::from(at.x), f64::from(at.y))
        };
        let measure = |text: &str| {
            let size = self
                .painter
                .layout_no_wrap(text.to_owned(), self.font.clone(), Color32::WHITE)
                .size();
            DVec2::new(f64::from(size.x), f64::from(size.y))
        };
        // To the right of a point: on a pixel grid clear of the cell column it sits in, in
        // continuous geometry just beside its dot, however far the view is zoomed in.
        let gridless = !scene
            .shapes
            .iter()
            .any(|shape| matches!(shape, Shape::Grid { .. }));
        let offset = if gridless {
            12.0
        } else {
            f64::from((self.canvas.zoom * 0.5 + 4.0).max(9.0))
        };
        let rect = self.rect;
        let space = stepwise_core::LabelSpace {
            to_screen: &to_screen,
            measure: &measure,
            offset,
            bounds: (
                DVec2::new(f64::from(rect.left()), f64::from(rect.top())),
                DVec2::new(f64::from(rect.right()), f64::from(rect.bottom())),
            ),
        };
        for label in stepwise_core::place_labels(scene, &space) {
            let at = pos2(label.at.x as f32, label.at.y as f32);
            let rgba = self.palette.color(label.role);
            if let Some(alpha) = label.backing_alpha() {
                self.label(at, &label.text, Align2::LEFT_CENTER, rgba, alpha);
            } else {
                self.painter.text(
                    at,
                    Align2::LEFT_CENTER,
                    &label.text,
                    self.font.clone(),
                    color(rgba),
                );
            }
        }
    }

    /// Text on a translucent backing of opacity `alpha`, so it stays readable over lines and cells.
    fn label(&self, at: Pos2, text: &str, align: Align2, rgba: Rgba, alpha: u8) {
        let galley = self
            .painter
            .layout_no_wrap(text.to_owned(), self.font.clone(), color(rgba));
        let rect = align.anchor_size(at, galley.size());
        let [r, g, b, _] = self.palette.background;
        self.painter.rect_filled(
            rect.expand(2.0),
            3.0,
            Color32::from_rgba_unmultiplied(r, g, b, alpha),
        );
        self.painter.galley(rect.min, galley, color(rgba));
    }

    fn grid(&self, min: [i64; 2], max: [i64; 2]) {
        let zoom = self.canvas.zoom;
        let (lo, hi) = self.visible_cells(min, max);
        if lo[0] > hi[0] || lo[1] > hi[1] {
            return;
        }
        let stroke = Stroke::new(1.0, color(self.palette.grid));
        let bottom = self
            .screen(DVec2::new(0.0, min[1] as f64 - 0.5))
            .y
            .min(self.rect.bottom());
        let top = self
            .screen(DVec2::new(0.0, max[1] as f64 + 0.5))
            .y
            .max(self.rect.top());
        let left = self
            .screen(DVec2::new(min[0] as f64 - 0.5, 0.0))
            .x
            .max(self.rect.left());
        let right = self
            .screen(DVec2::new(max[0] as f64 + 0.5, 0.0))
            .x
            .min(self.rect.right());
        if zoom >= 6.0 {
            for x in lo[0]..=hi[0] + 1 {
                let sx = self.screen(DVec2::new(x as f64 - 0.5, 0.0)).x;
                self.painter
                    .line_segment([pos2(sx, top), pos2(sx, bottom)], stroke);
            }
            for y in lo[1]..=hi[1] + 1 {
                let sy = self.screen(DVec2::new(0.0, y as f64 - 0.5)).y;
                self.painter
                    .line_segment([pos2(left, sy), pos2(right, sy)], stroke);
            }
        }
        // Coordinate labels every few cells, along the visible lower and left edges.
        let every = stepwise_core::label_interval(f64::from(zoom), 36.0);
        let label_color = color(self.palette.guide);
        let font = FontId::monospace(12.0);
        let label_y = (bottom + 2.0).min(self.rect.bottom() - 14.0);
        for x in (lo[0]..=hi[0]).filter(|x| x.rem_euclid(every) == 0) {
            let sx = self.screen(DVec2::new(x as f64, 0.0)).x;
            self.painter.text(
                pos2(sx, label_y),
                Align2::CENTER_TOP,
                x.to_string(),
                font.clone(),
                label_color,
            );
        }
        let label_x = (left - 4.0).max(self.rect.left() + 30.0);
        for y in (lo[1]..=hi[1]).filter(|y| y.rem_euclid(every) == 0) {
            let sy = self.screen(DVec2::new(0.0, y as f64)).y;
            self.painter.text(
                pos2(label_x, sy),
                Align2::RIGHT_CENTER,
                y.to_string(),
                font.clone(),
                label_color,
            );
        }
    }
}

/// Whether a corner of the closed outline `points` is sharper than about 20 degrees, where a
/// mitred join would stick out far beyond the corner.
fn has_sharp_corner(points: &[Pos2]) -> bool {
    let count = points.len();
    (0..count).any(|i| {
        let corner = points[i];
        let before = points[(i + count - 1) % count] - corner;
        let after = points[(i + 1) % count] - corner;
        let lengths = before.length() * after.length();
        lengths > 0.0 && before.dot(after) / lengths > 0.94
    })
}
