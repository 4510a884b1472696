//! The Stepwise desktop app.
//!
//! ```text
//! stepwise_app [--open '#<algorithm id>?<key>=<value>&...&step=<k>'] [--screenshot out.png]
//! ```
//!
//! `--open` takes a share link's hash (the part from `#`). `--screenshot` saves the first frames'
//! picture of the window to a PNG and exits, for smoke tests.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> anyhow::Result<()> {
    native::run()
}

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::path::PathBuf;

    use anyhow::{Context as _, bail};

    struct Args {
        open: Option<String>,
        screenshot: Option<PathBuf>,
    }

    fn parse_args() -> anyhow::Result<Args> {
        let mut args = Args {
            open: None,
            screenshot: None,
        };
        let mut iter = std::env::args().skip(1);
        while let Some(arg) = iter.next() {
            match arg.as_str() {
                "--open" => {
                    args.open = Some(
                        iter.next()
                            .context("--open needs a share link such as '#<algorithm id>?<key>=<value>&step=<k>'")?,
                    );
                }
                "--screenshot" => {
                    args.screenshot = Some(
                        iter.next()
                            .context("--screenshot needs a file name")?
                            .into(),
                    );
                }
                "--help" | "-h" => {
                    println!("stepwise_app [--open '<share link hash>'] [--screenshot out.png]");
                    std::process::exit(0);
                }
                other => bail!("unknown argument `{other}`; try --help"),
            }
        }
        Ok(args)
    }

    pub fn run() -> anyhow::Result<()> {
        env_logger::init();
        let args = parse_args()?;
        let options = eframe::NativeOptions {
            viewport: egui::ViewportBuilder::default()
                .with_title("Stepwise")
                .with_inner_size([1280.0, 800.0])
                .with_min_inner_size([640.0, 420.0]),
            persist_window: args.screenshot.is_none(),
            ..Default::default()
        };
        let open = args.open.clone();
        let screenshot = args.screenshot.clone();
        eframe::run_native(
            "Stepwise",
            options,
            Box::new(move |cc| {
                let app = stepwise_app::create_app(cc, open.as_deref());
                Ok(match screenshot {
                    Some(path) => Box::new(Screenshotter {
                        app,
                        path,
                        frames: 0,
                        requested: false,
                    }),
                    None => Box::new(app),
                })
            }),
        )
        .map_err(|error| anyhow::anyhow!("could not open the window: {error}"))
    }

    /// Runs the app for a few frames, saves a screenshot of the window and closes it.
    struct Screenshotter {
        app: stepwise_app::StepwiseApp,
        path: PathBuf,
        frames: u32,
        requested: bool,
    }

    impl eframe::App for Screenshotter {
        fn update(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
            self.app.ui(ctx);
            self.frames += 1;
            let image = ctx.input(|i| {
                i.raw.events.iter().find_map(|event| match event {
                    egui::Event::Screenshot { image, .. } => Some(image.clone()),
                    _ => None,
                })
            });
            if let Some(image) = image {
                let [width, height] = image.size;
                let bytes: Vec<u8> = image
                    .pixels
                    .iter()
                    .flat_map(egui::Color32::to_array)
                    .collect();
                let result = image::RgbaImage::from_raw(width as u32, height as u32, bytes)
                    .context("screenshot size")
                    .and_then(|picture| picture.save(&self.path).context("writing the screenshot"));
                if let Err(error) = result {
                    eprintln!("error: {error:#}");
                    std::process::exit(1);
                }
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            } else if self.frames >= 3 && !self.requested {
                // A few frames let fonts and layout settle before the picture is taken.
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(egui::UserData::default()));
                self.requested = true;
            }
            ctx.request_repaint();
        }
    }
}
