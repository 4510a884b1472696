//! The app: sidebar, canvas, listing and variables, player, share links, shortcuts.

use std::time::Duration;

use egui::{Align, Color32, Key, Layout, Modifiers, RichText, Ui};
use stepwise_core::{Link, Run};

mod details;
mod narrow;
mod player;

use crate::export::Export;
use crate::images::{ImageFile, ImageOpener};
use crate::panels::Panels;
use crate::settings::Settings;
use crate::views::{View, registry};

/// Something the player does; keys, buttons and the browser's page-level key listener all end here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Command {
    /// One step forward.
    Step,
    /// One step back.
    Back,
    /// To the next milestone.
    NextMilestone,
    /// To the previous milestone.
    PreviousMilestone,
    /// To the next phase (a polygon, a region, a pass: the coarse level above milestones).
    NextPhase,
    /// To the previous phase.
    PreviousPhase,
    /// To step 0.
    Home,
    /// To the last step.
    End,
    /// Start or stop playback.
    TogglePlay,
    /// Play faster.
    Faster,
    /// Play slower.
    Slower,
    /// Presenter mode on or off.
    TogglePresenter,
    /// The shortcut overlay on or off.
    ToggleHelp,
    /// Close overlays.
    Escape,
}

/// The keyboard shortcuts, as the overlay lists them.
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("Right, PageDown, Space", "step"),
    ("Left, PageUp", "step back"),
    ("Shift+Right / Shift+Left", "next / previous milestone"),
    (
        "Ctrl+Right / Ctrl+Left, Shift+PageDown / Shift+PageUp",
        "next / previous phase (polygon, region, pass)",
    ),
    ("Home / End", "first / last step"),
    ("P", "play / pause"),
    ("+ / -", "faster / slower"),
    ("F", "presenter mode"),
    ("?", "this overlay"),
    ("Esc", "close overlays"),
];

/// What the pointer and touch do on the canvas, for the help overlay.
pub const GESTURES: &[(&str, &str)] = &[
    (
        "drag a handle",
        "move that point of the input (after a few pixels of travel)",
    ),
    (
        "click the picture",
        "pick a point, where the algorithm takes one (the chart's colour)",
    ),
    (
        "drag the background",
        "pan; in 3D scenes turn (Shift+drag pans)",
    ),
    ("wheel, pinch", "zoom about the pointer"),
    ("double-click, double-tap", "fit the picture to the view"),
];

/// How long a passing notice ("Link copied.") stays, in seconds.
const NOTICE_SECONDS: f64 = 3.0;

/// Ids of the side panels, whose remembered widths "Reset layout" forgets.
const ALGORITHMS_PANEL: &str = "algorithms";
const DETAILS_PANEL: &str = "details";

/// The registry index of the default view (the algorithm the registry opens with).
fn default_view(views: &[View]) -> usize {
    let default = stepwise_algorithms::DEFAULT_ALGORITHM;
    views
        .iter()
        .position(|view| view.meta().id == default)
        .unwrap_or(0)
}

/// The Stepwise app. [`StepwiseApp::ui`] draws one frame and is what tests drive.
pub struct StepwiseApp {
    views: Vec<View>,
    selected: usize,
    panels: Panels,
    /// Persisted preferences.
    pub settings: Settings,
    playing: bool,
    /// Fractional steps owed to playback.
    play_debt: f64,
    last_play_time: Option<f64>,
    filter: String,
    notice: Option<String>,
    show_help: bool,
    export: Export,
    frames: u64,
    /// Commands from outside egui's event loop (the browser's page-level key listener).
    pending: std::sync::mpsc::Receiver<Command>,
    sender: std::sync::mpsc::Sender<Command>,
    /// The hash last written to the address bar.
    written_hash: String,
    /// When the notice shown goes away by itself (egui time, seconds); `None`: it stays until
    /// dismissed.
    notice_expires: Option<(f64, String)>,
    /// A panic message for the next frame (the browser test's crash hook, [`Self::panic_next_frame`]).
    pending_panic: Option<String>,
    /// The longest frame since [`Self::take_slowest_frame`] was last called.
    slowest_frame: Duration,
    /// The drawer open over a narrow window's canvas (the algorithm list or the input).
    drawer: Option<narrow::Drawer>,
    /// Where the user's images come from: files dropped on the app, the desktop's dialog.
    images: ImageOpener,
}

impl StepwiseApp {
    /// The app with `settings`, opening `hash` (a share link) if given.
    pub fn new(settings: Settings, hash: Option<&str>) -> Self {
        let (sender, pending) = std::sync::mpsc::channel();
        let views = registry();
        let mut app = Self {
            selected: default_view(&views),
            views,
            panels: Panels::default(),
            settings,
            playing: false,
            play_debt: 0.0,
            last_play_time: None,
            filter: String::new(),
            notice: None,
            show_help: false,
            export: Export::default(),
            frames: 0,
            pending,
            sender,
            written_hash: String::new(),
            pending_panic: None,
            drawer: None,
            images: ImageOpener::default(),
            notice_expires: None,
            slowest_frame: Duration::ZERO,
        };
        if let Some(hash) = hash {
            app.open_link(hash);
        }
        app
    }

    /// Keeps the desktop's file dialogs inside `folder`: they open there, and a file chosen
    /// elsewhere is neither read nor written (the event fuzz test, which clicks and types at
    /// random, saves its exports into a scratch folder this way).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn confine_files_to(&mut self, folder: std::path::PathBuf) {
        let dialogs = crate::files::Dialogs::confined_to(folder);
        self.images.dialogs = dialogs.clone();
        self.export.dialogs = dialogs;
    }

    /// A sender for commands from outside the UI; each send should be followed by a repaint request.
    pub fn command_sender(&self) -> std::sync::mpsc::Sender<Command> {
        self.sender.clone()
    }

    /// Makes the next frame panic with `message`, as a bug would: the browser test checks that the
    /// page then shows the crash message instead of a frozen canvas.
    pub fn panic_next_frame(&mut self, message: String) {
        self.pending_panic = Some(message);
    }

    /// Frames drawn so far: tests check that nothing is drawn while nothing changes.
    pub fn frame_count(&self) -> u64 {
        self.frames
    }

    /// The id of the algorithm shown.
    pub fn selected_id(&self) -> &'static str {
        self.view().meta().id
    }

    /// The direction the user has turned a scene in space to (`None`: the scene's own).
    pub fn orbit(&self) -> Option<stepwise_core::Orbit> {
        self.panels.orbit()
    }

    /// The current step of the shown run (0 when the input is invalid).
    pub fn step_index(&self) -> usize {
        self.view().run().map_or(0, Run::step_index)
    }

    /// Steps in the shown run (0 when the input is invalid).
    pub fn total_steps(&self) -> usize {
        self.view().run().map_or(0, Run::total_steps)
    }

    /// The listing line the last step executed, as displayed (number and text), if any.
    pub fn highlighted_line(&self) -> Option<String> {
        let run = self.view().run()?;
        let line = usize::from(run.event()?.line);
        run.listing()
            .lines
            .get(line)
            .map(|text| details::listing_line_text(line, text))
    }

    /// The message shown in the banner, if any.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    fn view(&self) -> &View {
        // `selected` always indexes the registry, which is never empty.
        &self.views[self.selected]
    }

    fn view_mut(&mut self) -> &mut View {
        &mut self.views[self.selected]
    }

    /// Where each drag handle was drawn in the last frame (screen points), by its index: for tests
    /// and automation.
    pub fn handle_screens(&self) -> Vec<(usize, egui::Pos2)> {
        self.panels.handle_screens()
    }

    /// The share link of the current state, as a hash.
    pub fn hash(&self) -> String {
        self.view().link(Some(self.step_index())).to_hash()
    }

    /// Opens a share link. A bad link leaves a short message and the algorithm it names with its
    /// example input, or the default view when it names none.
    pub fn open_link(&mut self, hash: &str) {
        match self.try_open_link(hash) {
            Ok(None) => {}
            Ok(Some(notice)) => self.notice = Some(notice),
            Err(message) => {
                let named = Link::parse(hash)
                    .ok()
                    .flatten()
                    .and_then(|link| self.views.iter().position(|view| view.meta().id == link.id));
                let shown = if named.is_some() {
                    "Showing its example input"
                } else {
                    "Showing the default view"
                };
                self.notice = Some(format!("Could not open the link: {message}. {shown}."));
                self.selected = named.unwrap_or_else(|| default_view(&self.views));
                self.view_mut().reset_input();
                if let Some(run) = self.view_mut().run_mut() {
                    run.seek(0);
                }
            }
        }
        self.panels.reset();
    }

    /// Opens a link; a link whose step lies past the end opens at the last step, with a notice.
    fn try_open_link(&mut self, hash: &str) -> Result<Option<String>, String> {
        let Some(link) = Link::parse(hash)? else {
            return Ok(None);
        };
        let index = self
            .views
            .iter()
            .position(|view| view.meta().id == link.id)
            .ok_or_else(|| format!("there is no algorithm `{}`", link.id))?;
        let missing = self.views[index].apply_link(&link)?;
        self.selected = index;
        let missing_notice = (!missing.is_empty()).then(|| {
            format!(
                "This link names the image {}, which is not open here: a link carries an \
                 image's name, not its pixels. Drop the image on the page to use it; until then \
                 the texture is the script's line texture.",
                missing.join(", ")
            )
        });
        if self.view().building().is_some() {
            // The step is reached (or found past the end) as the run is built.
            self.view_mut().seek_when_built(link.step.unwrap_or(0));
            return Ok(missing_notice);
        }
        if let Some(run) = self.view_mut().run_mut() {
            let total = run.total_steps();
            let step = link.step.unwrap_or(0);
            if step > total {
                run.seek(total);
                return Ok(Some(format!(
                    "The link's step {step} is past the end of this run ({total}); showing the last step."
                )));
            }
            run.seek(step);
        }
        Ok(missing_notice)
    }

    /// Exports the current state as from the export window's Save button, with its settings (a GIF
    /// covers the run's milestones, at most [`crate::export::MAX_GIF_FRAMES`]). In the browser this
    /// starts a download; natively it opens the save dialog. Returns the status message.
    pub fn export(&mut self, format: crate::Format) -> String {
        let palette = self.settings.palette();
        let selected = self.selected;
        let message = match self.views[selected].run_mut() {
            Some(run) => self.export.save(run, format, palette),
            None => "Nothing to export: the input is invalid.".to_owned(),
        };
        self.notice = Some(message.clone());
        message
    }

    /// Presenter mode on or off. Turning it on hides the algorithm list, so that the enlarged canvas
    /// keeps its room on a projector (the list comes back with the "Algorithms" button).
    fn toggle_presenter(&mut self) {
        self.settings.presenter = !self.settings.presenter;
        self.settings.show_algorithms = !self.settings.presenter;
        self.panels.refit();
    }

    fn toggle_play(&mut self) {
        self.playing = !self.playing;
        self.last_play_time = None;
        self.play_debt = 0.0;
        if self.playing
            && let Some(run) = self.view_mut().run_mut()
            && run.step_index() == run.total_steps()
            && run.is_complete()
        {
            // Playing a finished run starts it over.
            run.seek(0);
        }
    }

    /// Reads the keyboard. PageDown/PageUp (what presenter clickers send) work even while a text
    /// field has focus; the other keys only when nobody is typing.
    fn shortcuts(&mut self, ctx: &egui::Context) {
        let typing = ctx.wants_keyboard_input();
        let commands = ctx.input_mut(|input| {
            let mut commands = Vec::new();
            // Several presses can arrive in one frame (fast typing, a clicker's repeat): each counts.
            let mut take = |modifiers: Modifiers, key: Key, command: Command| {
                let presses = input.count_and_consume_key(modifiers, key);
                commands.extend(std::iter::repeat_n(command, presses));
            };
            // Modified keys first: a plain key also matches some extra modifiers.
            take(Modifiers::SHIFT, Key::PageDown, Command::NextPhase);
            take(Modifiers::SHIFT, Key::PageUp, Command::PreviousPhase);
            take(Modifiers::NONE, Key::PageDown, Command::Step);
            take(Modifiers::NONE, Key::PageUp, Command::Back);
            if !typing {
                // Shift combinations first: plain keys ignore extra Shift.
                take(Modifiers::COMMAND, Key::ArrowRight, Command::NextPhase);
                take(Modifiers::COMMAND, Key::ArrowLeft, Command::PreviousPhase);
                take(Modifiers::SHIFT, Key::ArrowRight, Command::NextMilestone);
                take(Modifiers::SHIFT, Key::ArrowLeft, Command::PreviousMilestone);
                take(Modifiers::NONE, Key::ArrowRight, Command::Step);
                take(Modifiers::NONE, Key::Space, Command::Step);
                take(Modifiers::NONE, Key::ArrowLeft, Command::Back);
                take(Modifiers::NONE, Key::Home, Command::Home);
                take(Modifiers::NONE, Key::End, Command::End);
                take(Modifiers::NONE, Key::P, Command::TogglePlay);
                take(Modifiers::NONE, Key::Plus, Command::Faster);
                take(Modifiers::NONE, Key::Equals, Command::Faster);
                take(Modifiers::NONE, Key::Minus, Command::Slower);
                take(Modifiers::NONE, Key::F, Command::TogglePresenter);
                take(Modifiers::NONE, Key::Questionmark, Command::ToggleHelp);
            }
            take(Modifiers::NONE, Key::Escape, Command::Escape);
            commands
        });
        for command in commands {
            self.command(command);
        }
    }

    /// Advances playback by the time since the last frame and schedules the next frame.
    fn play(&mut self, ctx: &egui::Context) {
        if !self.playing {
            return;
        }
        let now = ctx.input(|i| i.time);
        let speed = self.settings.speed;
        if let Some(last) = self.last_play_time {
            self.play_debt += (now - last) * speed;
        } else {
            self.play_debt = 1.0;
        }
        self.last_play_time = Some(now);
        let steps = self.play_debt.floor();
        self.play_debt -= steps;
        let mut finished = true;
        if let Some(run) = self.view_mut().run_mut() {
            run.seek(run.step_index() + steps as usize);
            // At the end of the part built so far, playback waits for the rest.
            finished = run.step_index() == run.total_steps() && run.is_complete();
        }
        if finished {
            self.playing = false;
        } else {
            ctx.request_repaint_after(Duration::from_secs_f64((1.0 - self.play_debt) / speed));
        }
    }

    /// Draws one frame.
    pub fn ui(&mut self, ctx: &egui::Context) {
        let frame_start = web_time::Instant::now();
        self.frames += 1;
        let before = self.fingerprint();
        while let Ok(command) = self.pending.try_recv() {
            self.command(command);
        }
        self.settings.apply(ctx);
        // A long run is built a slice per frame, so that frames keep coming while it grows.
        if let Some(notice) = self.view_mut().build_slice(crate::views::BUILD_PER_FRAME) {
            self.notice = Some(notice);
        }
        if self.view().building().is_some() {
            ctx.request_repaint();
        }
        self.shortcuts(ctx);
        for file in self.images.files(ctx) {
            self.open_image(file, ctx.input(|i| i.time));
        }
        self.play(ctx);

        if narrow::is_narrow(ctx) {
            self.narrow_ui(ctx);
        } else {
            self.drawer = None;
            self.wide_ui(ctx);
        }

        if self.show_help {
            self.help_ui(ctx);
        }
        crate::images::hover_ui(ctx);
        let palette = self.settings.palette();
        let selected = self.selected;
        if let Some(run) = self.views[selected].run_mut()
            && let Some(message) = self.export.window_ui(ctx, run, palette)
        {
            self.notice = Some(message);
        }

        let hash = self.hash();
        if hash != self.written_hash {
            crate::platform::replace_hash(&hash);
            self.written_hash = hash;
        }
        // A change made late in the frame (a button at the bottom, the export window) is drawn by
        // one more frame; nothing else asks for frames, so an unchanged state stays idle.
        if self.fingerprint() != before {
            ctx.request_repaint();
        }
        // egui 0.33 keeps the focus on a widget that was not drawn this frame (a panel that a
        // narrow layout dropped) and names it as the focused node of its AccessKit tree, which is
        // then invalid: AccessKit's consumer panics on it (the event fuzz found this). Let such a
        // focus go.
        if let Some(focused) = ctx.memory(egui::Memory::focused)
            && !ctx.viewport(|viewport| viewport.this_pass.widgets.get(focused).is_some())
        {
            ctx.memory_mut(|memory| memory.surrender_focus(focused));
        }
        // The arrow keys are the player's here, not egui's focus navigation, which (in 0.33)
        // can move the focus at the end of the pass to a widget used this pass but not focusable
        // in it, again an invalid AccessKit tree (the event fuzz found this). Tab still moves
        // the focus: that is resolved while widgets are drawn.
        ctx.memory_mut(|memory| memory.move_focus(egui::FocusDirection::None));
        self.slowest_frame = self.slowest_frame.max(frame_start.elapsed());
    }

    /// The layout of a laptop or a projector: the algorithm list at the left, the canvas in the
    /// middle, the input, narration and listing at the right, the player under them.
    fn wide_ui(&mut self, ctx: &egui::Context) {
        egui::TopBottomPanel::top("top_bar").show(ctx, |ui| self.top_bar_ui(ui));
        egui::TopBottomPanel::bottom("player")
            .resizable(false)
            .show(ctx, |ui| self.player_ui(ui));
        if self.settings.show_algorithms {
            // Remembered widths are clamped to the window each frame: a panel squeezed by a
            // narrow window comes back when the window grows (and after a reload).
            let width = ctx.content_rect().width();
            egui::SidePanel::left(ALGORITHMS_PANEL)
                .resizable(true)
                .default_width(210.0)
                .min_width(160.0_f32.min(width * 0.25))
                .max_width(width * 0.25)
                .show(ctx, |ui| self.algorithms_ui(ui));
        }
        if self.settings.show_details {
            let width = ctx.content_rect().width();
            egui::SidePanel::right(DETAILS_PANEL)
                .resizable(true)
                .default_width(470.0)
                .min_width(300.0_f32.min(width * 0.45))
                .max_width(width * 0.45)
                .show(ctx, |ui| self.details_ui(ui));
        }
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ctx, |ui| self.canvas_ui(ui));
    }

    /// The longest time [`Self::ui`] took since the last call (building a slice of a long run
    /// included; painting, which eframe does after it, not), and starts measuring again.
    pub fn take_slowest_frame(&mut self) -> Duration {
        std::mem::take(&mut self.slowest_frame)
    }

    /// Everything whose change must be shown.
    fn fingerprint(&self) -> (String, Option<String>, bool, bool, Settings, bool) {
        (
            self.hash(),
            self.notice.clone(),
            self.show_help,
            self.export.open,
            self.settings.clone(),
            self.export.dialog_open(),
        )
    }

    /// The theme button's label: the theme it switches to.
    fn theme_label(&self) -> &'static str {
        if self.settings.dark {
            "Light theme"
        } else {
            "Dark theme"
        }
    }

    /// The presenter button's label: whether presenter mode is on.
    fn presenter_label(&self) -> &'static str {
        if self.settings.presenter {
            "Presenter: on"
        } else {
            "Presenter: off"
        }
    }

    /// Opens a dropped or chosen image and makes it the texture of the input shown, if that
    /// takes one; the notice says what happened.
    fn open_image(&mut self, file: ImageFile, now: f64) {
        let image = match crate::images::open(file) {
            Ok(image) => image,
            Err(message) => {
                self.notice = Some(message);
                return;
            }
        };
        let title = self.view().meta().title;
        if let Some(field) = self.view_mut().use_image(&image.name) {
            self.panels.refit();
            self.passing_notice(
                &format!("Your image {} is the {field} now.", image.describe()),
                now,
            );
        } else {
            // Passing, if slowly: it should not stay over the texture algorithm chosen next.
            self.notice_for(
                &format!(
                    "Your image {} is open. {title} takes no texture: in a texture algorithm \
                     (8.5, 11.3.2) choose \"your image\" as the texture.",
                    image.describe()
                ),
                now,
                4.0,
            );
        }
    }

    /// Copies the share link of this state and says so in a passing notice.
    fn copy_link(&mut self, ui: &Ui) {
        ui.ctx().copy_text(crate::platform::share_url(&self.hash()));
        self.passing_notice("Link copied.", ui.input(|i| i.time));
    }

    fn top_bar_ui(&mut self, ui: &mut Ui) {
        let meta = self.view().meta();
        ui.horizontal(|ui| {
            // The buttons go in first, from the right; the title takes what is left and truncates.
            ui.with_layout(Layout::right_to_left(Align::Center), |ui| {
                if ui
                    .button("?")
                    .on_hover_text("Keyboard shortcuts (?)")
                    .clicked()
                {
                    self.show_help = !self.show_help;
                }
                if ui
                    .button(self.presenter_label())
                    .on_hover_text("Larger, high-contrast display (F)")
                    .clicked()
                {
                    self.toggle_presenter();
                }
                if self.settings.presenter {
                    let lock = if self.settings.input_locked {
                        "Canvas locked"
                    } else {
                        "Lock canvas"
                    };
                    if ui
                        .selectable_label(self.settings.input_locked, lock)
                        .on_hover_text("Nothing on the canvas edits the input; keys still step")
                        .clicked()
                    {
                        self.settings.input_locked = !self.settings.input_locked;
                    }
                }
                if ui.button(self.theme_label()).clicked() {
                    self.settings.dark = !self.settings.dark;
                }
                self.images.button_ui(ui);
                if ui
                    .button("Export")
                    .on_hover_text("PNG, SVG or GIF")
                    .clicked()
                {
                    self.export.open = true;
                }
                if ui
                    .button("Copy link")
                    .on_hover_text("A link to this algorithm, input and step")
                    .clicked()
                {
                    self.copy_link(ui);
                }
                let details = ui.toggle_value(&mut self.settings.show_details, "Listing");
                let algorithms = ui.toggle_value(&mut self.settings.show_algorithms, "Algorithms");
                if details.changed() || algorithms.changed() {
                    self.panels.refit();
                }
                ui.with_layout(Layout::left_to_right(Align::Center), |ui| {
                    ui.heading("Stepwise");
                    ui.separator();
                    let title = RichText::new(format!("{} {}", meta.section, meta.title)).strong();
                    ui.add(egui::Label::new(title).truncate());
                });
            });
        });
        self.notice_ui(ui);
    }

    /// The notice under the top bar (an error, "Link copied."), with its Dismiss button.
    fn notice_ui(&mut self, ui: &mut Ui) {
        // A passing notice ("Link copied.") fades after a few seconds; a notice set since stays.
        if let Some((expires, text)) = &self.notice_expires {
            let now = ui.input(|i| i.time);
            if self.notice.as_ref() != Some(text) {
                // Another notice took its place; that one stays.
                self.notice_expires = None;
            } else if now >= *expires {
                self.notice = None;
                self.notice_expires = None;
            } else {
                ui.ctx()
                    .request_repaint_after(Duration::from_secs_f64(expires - now));
            }
        }
        if let Some(notice) = self.notice.clone() {
            // Wrapped: a long message must not widen the top bar and push its buttons off screen.
            ui.horizontal_wrapped(|ui| {
                ui.colored_label(Color32::from_rgb(200, 120, 0), notice);
                if ui.small_button("Dismiss").clicked() {
                    self.notice = None;
                }
            });
        }
    }

    fn algorithms_ui(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            let label = ui.label("Filter");
            ui.add(egui::TextEdit::singleline(&mut self.filter).hint_text("e.g. circle or 6.2"))
                .labelled_by(label.id);
        });
        ui.separator();
        // ASCII case folding: the titles' letters are ASCII, and the web module then needs no Unicode
        // case tables.
        let filter = self.filter.to_ascii_lowercase();
        let mut chapter = None;
        let mut choose = None;
        crate::panels::touch_scroll(egui::ScrollArea::vertical(), ui).show(ui, |ui| {
            for (index, view) in self.views.iter().enumerate() {
                let meta = view.meta();
                let text = format!("{} {}", meta.section, meta.title);
                if !filter.is_empty()
                    && !text.to_ascii_lowercase().contains(&filter)
                    && !meta.id.contains(&filter)
                {
                    continue;
                }
                if chapter != Some(meta.chapter) {
                    chapter = Some(meta.chapter);
                    ui.add_space(4.0);
                    ui.label(RichText::new(meta.chapter.to_string()).strong());
                }
                if ui.selectable_label(index == self.selected, text).clicked() {
                    choose = Some(index);
                }
            }
        });
        if let Some(index) = choose
            && index != self.selected
        {
            self.selected = index;
            self.playing = false;
            if let Some((_, text)) = self.notice_expires.take()
                && self.notice.as_ref() == Some(&text)
            {
                // A passing notice was about the algorithm left.
                self.notice = None;
            }
            self.panels.reset();
        }
    }

    fn canvas_ui(&mut self, ui: &mut Ui) {
        let palette = self.settings.palette();
        let stroke_scale = self.settings.stroke_scale();
        let Some(shown) = self.view_mut().shown() else {
            // Readable from the back row: the reason in the warning colour, large, on the canvas
            // where the picture would be.
            let reason = self.view().error().unwrap_or_default().to_owned();
            ui.centered_and_justified(|ui| {
                let colour = ui.visuals().warn_fg_color;
                ui.label(
                    RichText::new(format!(
                        "The input cannot run:\n{reason}\n\nFix it on the right to see the algorithm."
                    ))
                    .size(20.0)
                    .color(colour),
                )
            });
            return;
        };
        // In presenter mode with the canvas locked, no handle is offered and clicks pick nothing.
        let locked = self.settings.presenter && self.settings.input_locked;
        let handles: &[stepwise_core::edit::Handle] = if locked { &[] } else { &shown.handles };
        let response = self
            .panels
            .panels_ui(ui, &shown.scene, handles, palette, stroke_scale);
        if let Some((index, world)) = response.dragged {
            self.view_mut().drag_handle(index, world);
        }
        if let Some(world) = response.clicked.filter(|_| !locked) {
            let view = shown.scene.view;
            let on_picture = world.cmpge(view.min).all() && world.cmple(view.max).all();
            match self.view_mut().click(world) {
                Ok(true) => self.panels.refit_beside_main(),
                Ok(false) => {}
                // A click beside the picture (on a title, to focus the canvas) picks nothing
                // silently; one on it says why that point cannot be picked.
                Err(_) if !on_picture => {}
                Err(message) => {
                    let now = ui.input(|i| i.time);
                    // Longer than a passing notice: the message says where to click instead.
                    self.notice_for(&format!("Not there: {message}."), now, 3.0);
                }
            }
        }
    }

    /// Whether the current run is still being built (the browser test waits on it).
    pub fn is_building(&self) -> bool {
        self.view().building().is_some()
    }

    /// Shows `text` for [`NOTICE_SECONDS`] from `now` (egui time).
    fn passing_notice(&mut self, text: &str, now: f64) {
        self.notice_for(text, now, 1.0);
    }

    /// Shows `text` for `times` [`NOTICE_SECONDS`] from `now`.
    fn notice_for(&mut self, text: &str, now: f64, times: f64) {
        self.notice = Some(text.to_owned());
        self.notice_expires = Some((now + times * NOTICE_SECONDS, text.to_owned()));
    }

    /// Forgets the panels' widths (and the canvas's pan and zoom): the layout the app opens with.
    pub fn reset_layout(&mut self, ctx: &egui::Context) {
        ctx.data_mut(|data| {
            for panel in [ALGORITHMS_PANEL, DETAILS_PANEL] {
                data.remove::<egui::containers::panel::PanelState>(egui::Id::new(panel));
            }
        });
        self.panels.reset();
        self.passing_notice("Layout reset.", ctx.input(|i| i.time));
    }

    fn help_ui(&mut self, ctx: &egui::Context) {
        let mut open = self.show_help;
        let mut reset = false;
        let room = ctx.content_rect().size();
        egui::Window::new("Keys, mouse and touch")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            // Fits a phone: never wider or taller than the window, scrolling inside.
            .max_width((room.x - 24.0).max(160.0))
            .max_height((room.y - 80.0).max(160.0))
            .show(ctx, |ui| {
                crate::panels::touch_scroll(egui::ScrollArea::vertical(), ui).show(ui, |ui| {
                    for (id, rows) in [("shortcuts", SHORTCUTS), ("gestures", GESTURES)] {
                        egui::Grid::new(id).striped(true).show(ui, |ui| {
                            for (keys, action) in rows {
                                ui.label(RichText::new(*keys).monospace());
                                ui.add(egui::Label::new(*action).wrap());
                                ui.end_row();
                            }
                        });
                        ui.separator();
                    }
                    if ui
                        .button("Reset layout")
                        .on_hover_text("Panel widths and the view as the app opens with them")
                        .clicked()
                    {
                        reset = true;
                    }
                });
            });
        self.show_help = open && self.show_help;
        if reset {
            self.reset_layout(ctx);
        }
    }
}

impl eframe::App for StepwiseApp {
    fn update(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        if let Some(message) = self.pending_panic.take() {
            panic!("{message}");
        }
        self.ui(ctx);
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        // The web handle reaches the app through this (frame counter, page-level keys).
        Some(self)
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        if let Ok(json) = serde_json::to_string(&self.settings) {
            storage.set_string(crate::SETTINGS_KEY, json);
        }
    }
}
