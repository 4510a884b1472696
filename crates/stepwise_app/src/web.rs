//! The browser entry: a handle that starts the app on a canvas and reports panics, as egui's demo
//! app and `eframe_template` do, plus the hooks `web/index.html` and the browser tests use.

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::*;

use crate::{Command, StepwiseApp};

/// The app running on a canvas.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
    /// The app's egui context, to request a repaint after a command from the page.
    context: Rc<RefCell<Option<egui::Context>>>,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the logger and the panic hook; call [`WebHandle::start`] next.
    #[wasm_bindgen(constructor)]
    #[expect(
        clippy::new_without_default,
        reason = "wasm-bindgen constructors take no Default"
    )]
    pub fn new() -> Self {
        let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
        Self {
            runner: eframe::WebRunner::new(),
            context: Rc::new(RefCell::new(None)),
        }
    }

    /// Starts the app on `canvas`, opening the page's hash as a share link.
    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        let hash = crate::platform::current_hash();
        let context = Rc::clone(&self.context);
        self.runner
            .start(
                canvas,
                eframe::WebOptions {
                    // eframe listens to touch moves on the document, which the browser makes a
                    // passive listener: a preventDefault there does nothing but log "Unable to
                    // preventDefault inside passive event listener" on every move. A pointer move
                    // has no default action to prevent (the page's `touch-action: none` keeps
                    // touches from scrolling it), so none is asked for.
                    should_prevent_default: Box::new(|event| {
                        !matches!(event, egui::Event::PointerMoved(_))
                    }),
                    ..eframe::WebOptions::default()
                },
                Box::new(move |cc| {
                    *context.borrow_mut() = Some(cc.egui_ctx.clone());
                    Ok(Box::new(crate::create_app(cc, hash.as_deref())))
                }),
            )
            .await
    }

    /// Stops the app and frees the canvas.
    pub fn destroy(&self) {
        self.runner.destroy();
    }

    /// Whether the app has panicked (the page then shows its crash message).
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app panicked.
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|summary| summary.message())
    }

    /// The panic's call stack, if the app panicked.
    pub fn panic_callstack(&self) -> Option<String> {
        self.runner
            .panic_summary()
            .map(|summary| summary.callstack())
    }

    /// Frames drawn so far (for the idle test: it must not grow while nothing changes).
    pub fn frame_count(&self) -> f64 {
        self.runner
            .app_mut::<StepwiseApp>()
            .map_or(0.0, |app| app.frame_count() as f64)
    }

    /// The current step of the shown run.
    pub fn step_index(&self) -> f64 {
        self.runner
            .app_mut::<StepwiseApp>()
            .map_or(0.0, |app| app.step_index() as f64)
    }

    /// The ids of every registered view, in sidebar order (the browser tests open each).
    pub fn algorithm_ids(&self) -> Vec<String> {
        crate::views::registry()
            .iter()
            .map(|view| view.meta().id.to_owned())
            .collect()
    }

    /// Carries out a player command sent by the page: `step`, `back`, `next-milestone`,
    /// `previous-milestone`, `next-phase`, `previous-phase`, `home`, `end`, `play`, `faster`, `slower`, `presenter`, `help`,
    /// `escape`. Used for keys pressed while the canvas does not have focus (presenter clickers).
    pub fn command(&self, name: &str) -> bool {
        let command = match name {
            "step" => Command::Step,
            "back" => Command::Back,
            "next-milestone" => Command::NextMilestone,
            "previous-milestone" => Command::PreviousMilestone,
            "next-phase" => Command::NextPhase,
            "previous-phase" => Command::PreviousPhase,
            "home" => Command::Home,
            "end" => Command::End,
            "play" => Command::TogglePlay,
            "faster" => Command::Faster,
            "slower" => Command::Slower,
            "presenter" => Command::TogglePresenter,
            "help" => Command::ToggleHelp,
            "escape" => Command::Escape,
            _ => return false,
        };
        let Some(mut app) = self.runner.app_mut::<StepwiseApp>() else {
            return false;
        };
        app.command(command);
        drop(app);
        self.repaint();
        true
    }

    /// Exports the current state as the export window's Save button does: `png`, `svg` or `gif`
    /// starts a download. Returns the status message (the browser tests use this).
    pub fn export(&self, format: &str) -> String {
        let format = match format {
            "png" => crate::Format::Png,
            "svg" => crate::Format::Svg,
            "gif" => crate::Format::Gif,
            other => return format!("unknown format `{other}`"),
        };
        let message = self.runner.app_mut::<StepwiseApp>().map_or_else(
            || "the app is not running".to_owned(),
            |mut app| app.export(format),
        );
        self.repaint();
        message
    }

    /// Opens a share link typed or pasted into the address bar (the page's `hashchange`).
    pub fn open_hash(&self, hash: &str) {
        if let Some(mut app) = self.runner.app_mut::<StepwiseApp>()
            && app.hash() != hash
        {
            app.open_link(hash);
        }
        self.repaint();
    }

    /// Whether the run shown is still being built a slice per frame (the browser test watches the
    /// frames keep coming meanwhile).
    pub fn is_building(&self) -> bool {
        self.runner
            .app_mut::<StepwiseApp>()
            .is_some_and(|app| app.is_building())
    }

    /// The longest time the app's own work took in one frame since the last call, in
    /// milliseconds (building a slice of a long run included; the browser's painting not).
    pub fn take_slowest_frame_ms(&self) -> f64 {
        self.runner
            .app_mut::<StepwiseApp>()
            .map_or(0.0, |mut app| app.take_slowest_frame().as_secs_f64() * 1e3)
    }

    /// The notice under the top bar (an error, "Your image ... is the texture now."), or an
    /// empty string (the browser test drops an image and reads what the app says).
    pub fn notice(&self) -> String {
        self.runner
            .app_mut::<StepwiseApp>()
            .and_then(|app| app.notice().map(str::to_owned))
            .unwrap_or_default()
    }

    /// Steps in the run shown (built so far).
    pub fn total_steps(&self) -> f64 {
        self.runner
            .app_mut::<StepwiseApp>()
            .map_or(0.0, |app| app.total_steps() as f64)
    }

    /// Test hook: the app panics with `message` in its next frame, as a bug would, so that the
    /// browser test can check the crash page (the message, named stack frames).
    pub fn force_panic(&self, message: &str) {
        if let Some(mut app) = self.runner.app_mut::<StepwiseApp>() {
            app.panic_next_frame(message.to_owned());
        }
        self.repaint();
    }

    /// Asks for a frame (the page calls this when the canvas gains or loses focus).
    pub fn repaint(&self) {
        if let Some(context) = self.context.borrow().as_ref() {
            context.request_repaint();
        }
    }
}
