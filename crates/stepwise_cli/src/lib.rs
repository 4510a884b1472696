//! `stepwise`: run Stepwise's algorithms headlessly. The binary is a thin `main` over [`run`], which
//! the argument fuzz target calls in-process.
//!
//! ```text
//! stepwise list
//! stepwise describe <id>
//! stepwise run <id> --input '<JSON>' --step 7 --events
//! stepwise export <id> --input '<JSON>' --out picture.gif
//! stepwise run --link '#<id>?<key>=<value>&...&step=<k>'
//! stepwise link <id> --input '<JSON>' --step 12
//! ```
//!
//! The ids come from the algorithm registry (`stepwise list`); the README shows examples.
//!
//! `--link` takes a share link copied from the app instead of an id and an input (its step is the
//! default `--step`); `link` turns an input back into such a link.
//!
//! Output is JSON on stdout. Bad input (malformed JSON, a missing or mistyped field, a value out of
//! range, an unknown algorithm, a step beyond the run) exits with code 2 and one line on stderr that
//! names the problem; other failures (an unwritable file) exit with code 1.

use std::ffi::OsString;
use std::io::Write;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use clap::{Parser, Subcommand, ValueEnum};
use stepwise_core::{Algorithm, Palette, Run};
use stepwise_render::{RenderOptions, render_gif, render_png, render_svg};

/// Steps through the classic computer-graphics algorithms of the lecture script, headlessly.
#[derive(Debug, Parser)]
#[command(name = "stepwise", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// One line per algorithm: `<id>\t<title>`.
    List,
    /// The algorithm's section, example input, input fields, presets and pseudocode, as JSON.
    Describe {
        /// Algorithm id, as `stepwise list` prints it.
        id: String,
    },
    /// Prints the share link of an input (the part of the app's address from `#`).
    Link {
        /// Algorithm id.
        id: String,
        /// The input as JSON.
        #[arg(long)]
        input: String,
        /// The step the link opens at.
        #[arg(long, allow_hyphen_values = true)]
        step: Option<usize>,
    },
    /// Runs an algorithm and prints the state at a step (default: the end) as JSON.
    Run {
        #[command(flatten)]
        source: Source,
        /// The step to report; 0 is before the first step.
        #[arg(long, allow_hyphen_values = true)]
        step: Option<usize>,
        /// Also print every step's line, milestone, narration and variables up to the reported step.
        #[arg(long)]
        events: bool,
    },
    /// Draws the state at a step as PNG or SVG, or the milestones up to it as an animated GIF.
    Export {
        #[command(flatten)]
        source: Source,
        /// The step to draw (GIF: the last frame); default: the end.
        #[arg(long, allow_hyphen_values = true)]
        step: Option<usize>,
        /// GIF only: the first frame's step (default 0).
        #[arg(long, default_value_t = 0)]
        from_step: usize,
        /// GIF only: one frame per step instead of one per milestone.
        #[arg(long)]
        every_step: bool,
        /// GIF only: milliseconds per frame.
        #[arg(long, default_value_t = 400)]
        frame_ms: u32,
        /// Picture pixels per grid cell.
        #[arg(long, default_value_t = 24.0)]
        scale: f64,
        /// Colour theme.
        #[arg(long, value_enum, default_value_t = Theme::Light)]
        theme: Theme,
        /// Draw the step's tables (edge tables, stacks, lists) as panels beside the picture.
        #[arg(long)]
        tables: bool,
        /// The file to write; its extension (.png, .svg, .gif) picks the format.
        #[arg(long)]
        out: PathBuf,
    },
}

/// What to run: an algorithm id with an input, or a share link.
#[derive(Debug, clap::Args)]
struct Source {
    /// Algorithm id.
    #[arg(required_unless_present = "link")]
    id: Option<String>,
    /// The input as JSON (see `describe` for an example).
    #[arg(long, required_unless_present = "link", conflicts_with = "link")]
    input: Option<String>,
    /// A share link from the app (`#<id>?<key>=<value>&...&step=<k>`) instead of an id
    /// and an input; its step is the default for --step.
    #[arg(long, conflicts_with = "id")]
    link: Option<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Theme {
    Light,
    Dark,
}

/// Most step records `run --events` prints (each is a line of narration and the variables).
const MAX_EVENTS: usize = 100_000;

/// Most pixels a GIF export draws over all its frames.
const MAX_GIF_PIXELS: u64 = 200_000_000;

/// Most frames a GIF export draws.
const MAX_GIF_FRAMES: usize = 2000;

/// A failure with its exit code: 2 for anything the user can fix in the command line.
enum Failure {
    Usage(String),
    Other(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(error: anyhow::Error) -> Self {
        Self::Other(error)
    }
}

fn usage(message: impl Into<String>) -> Failure {
    Failure::Usage(message.into())
}

/// Why a command failed, as the binary reports it: one line for stderr and an exit code.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Anything the user can fix in the command line (exit code 2).
    #[error("{0}")]
    Usage(String),
    /// Anything else, such as an unwritable file (exit code 1).
    #[error("{0}")]
    Failed(String),
}

impl CliError {
    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Usage(_) => 2,
            Self::Failed(_) => 1,
        }
    }
}

/// Runs the command line `args` (the program name first), writing what the command prints on
/// stdout to `out`. `--help` and `--version` write their text to `out` and succeed.
pub fn run<I, T>(args: I, out: &mut dyn Write) -> Result<(), CliError>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(error) if !error.use_stderr() => {
            // --help and --version print to stdout and succeed.
            return write_out(out, &error.render().to_string()).map_err(into_cli_error);
        }
        Err(error) => {
            // clap explains at length; the contract is one line, so keep its first and point to --help.
            let text = error.to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            return Err(CliError::Usage(format!("{first} (see `stepwise --help`)")));
        }
    };
    execute(cli.command, out).map_err(into_cli_error)
}

fn into_cli_error(failure: Failure) -> CliError {
    match failure {
        Failure::Usage(message) => CliError::Usage(format!("error: {message}")),
        Failure::Other(error) => CliError::Failed(format!("error: {error:#}")),
    }
}

fn execute(command: Command, out: &mut dyn Write) -> Result<(), Failure> {
    match command {
        Command::List => {
            let mut lines = String::new();
            for algorithm in stepwise_algorithms::registry() {
                let meta = algorithm.meta();
                lines.push_str(meta.id);
                lines.push('\t');
                lines.push_str(meta.title);
                lines.push('\n');
            }
            write_out(out, &lines)
        }
        Command::Describe { id } => describe(&id, out),
        Command::Link { id, input, step } => link(&id, &input, step, out),
        Command::Run {
            source,
            step,
            events,
        } => {
            let (mut run, link_step) = start(&source)?;
            let step = seek(run.as_mut(), step.or(link_step))?;
            let mut report = serde_json::json!({
                "algorithm": run.meta().id,
                "input": run.input(),
                "total_steps": run.total_steps(),
                "step": step,
                "finished": step == run.total_steps(),
                "output": run.output(),
            });
            if events {
                if step > MAX_EVENTS {
                    return Err(usage(format!(
                        "--events: {step} steps to report, over the limit of {MAX_EVENTS}; \
                         choose an earlier --step"
                    )));
                }
                let records = run.events_through(step);
                report["events"] = serde_json::to_value(records).context("serializing events")?;
            }
            print_json(&report, out)
        }
        Command::Export {
            source,
            step,
            from_step,
            every_step,
            frame_ms,
            scale,
            theme,
            tables,
            out,
        } => {
            if !(scale.is_finite() && (1.0..=256.0).contains(&scale)) {
                return Err(usage(format!("--scale {scale}: must be between 1 and 256")));
            }
            let options = RenderOptions {
                scale,
                palette: match theme {
                    Theme::Light => Palette::LIGHT,
                    Theme::Dark => Palette::DARK,
                },
                caption: true,
            };
            let (mut run, link_step) = start(&source)?;
            let step = seek(run.as_mut(), step.or(link_step))?;
            let picture = Picture {
                from_step,
                every_step,
                frame_ms,
                tables,
            };
            export(run.as_mut(), step, &picture, &options, &out)
        }
    }
}

/// `describe`: the algorithm's identity, example, fields, presets and listing.
fn describe(id: &str, out: &mut dyn Write) -> Result<(), Failure> {
    let algorithm = find(id)?;
    let meta = algorithm.meta();
    let presets: Vec<serde_json::Value> = algorithm
        .presets()
        .iter()
        .map(|(name, input)| serde_json::json!({"name": name, "input": input.to_json()}))
        .collect();
    print_json(
        &serde_json::json!({
        "id": meta.id,
        "title": meta.title,
        "section": meta.section,
        "chapter": meta.chapter,
        "example_input": algorithm.example_input(),
        "fields": algorithm.schema(),
        "presets": presets,
        "listing": algorithm.listing().lines,
        }),
        out,
    )
}

/// `link`: the share link of an input.
fn link(id: &str, input: &str, step: Option<usize>, out: &mut dyn Write) -> Result<(), Failure> {
    let algorithm = find(id)?;
    let json = parse_json(input)?;
    open_images(&json, "")?;
    let mut input = algorithm
        .input(&json)
        .map_err(|error| usage(format!("{id}: {error}")))?;
    // Only inputs that run have links: the app opens nothing else.
    let run = input
        .start()
        .map_err(|error| usage(format!("{id}: {error}")))?;
    if let Some(step) = step
        && step > run.total_steps()
    {
        return Err(usage(format!(
            "--step {step}: the run has only {} steps",
            run.total_steps()
        )));
    }
    let mut line = stepwise_core::Link::of(id, &mut *input, step).to_hash();
    line.push('\n');
    write_out(out, &line)
}

fn find(id: &str) -> Result<Box<dyn Algorithm>, Failure> {
    stepwise_algorithms::find(id).ok_or_else(|| {
        let known: Vec<&str> = stepwise_algorithms::registry()
            .iter()
            .map(|a| a.meta().id)
            .collect();
        usage(format!(
            "unknown algorithm `{id}`; known: {}",
            known.join(", ")
        ))
    })
}

fn parse_json(text: &str) -> Result<serde_json::Value, Failure> {
    serde_json::from_str(text).map_err(|error| usage(format!("malformed JSON: {error}")))
}

/// Starts the run an id and input, or a share link, name; with the link's step, if any.
fn start(source: &Source) -> Result<(Box<dyn Run>, Option<usize>), Failure> {
    if let Some(hash) = &source.link {
        let link = stepwise_core::Link::parse(hash)
            .map_err(|error| usage(format!("--link: {error}")))?
            .ok_or_else(|| usage("--link: the link is empty"))?;
        let algorithm = find(&link.id)?;
        let run = algorithm
            .input_from_link(&link)
            .and_then(|input| input.start())
            .map_err(|error| usage(format!("--link: {}: {error}", link.id)))?;
        return Ok((run, link.step));
    }
    let (Some(id), Some(input)) = (&source.id, &source.input) else {
        return Err(usage("give an algorithm id and --input, or --link"));
    };
    if let Ok(json) = serde_json::from_str::<serde_json::Value>(input) {
        open_images(&json, "")?;
    }
    let run = find(id)?
        .start_text(input)
        .map_err(|error| usage(format!("{id}: {error}")))?;
    Ok((run, None))
}

/// Opens the image files an input names as its textures (`{"texture": {"image": "photo.png"}}`,
/// the path relative to the working directory), so that the input finds them open; a file that
/// cannot be read or decoded, or is too large, is refused naming its field.
fn open_images(json: &serde_json::Value, path: &str) -> Result<(), Failure> {
    let child = |key: &str| {
        if path.is_empty() {
            key.to_owned()
        } else {
            format!("{path}.{key}")
        }
    };
    match json {
        serde_json::Value::Object(fields) => {
            if let (1, Some(serde_json::Value::String(file))) = (fields.len(), fields.get("image"))
            {
                let field = child("image");
                let cannot = |error: std::io::Error| {
                    usage(format!("{field}: cannot read `{file}`: {error}"))
                };
                let limit = stepwise_algorithms::texture::images::MAX_FILE_BYTES;
                if std::fs::metadata(file).map_err(cannot)?.len() > limit {
                    return Err(usage(format!(
                        "{field}: `{file}` is larger than {} MB, more than any image accepted needs",
                        limit >> 20
                    )));
                }
                let bytes = std::fs::read(file).map_err(cannot)?;
                stepwise_algorithms::texture::images::load(file, &bytes)
                    .map_err(|error| usage(format!("{field}: {error}")))?;
                return Ok(());
            }
            for (key, value) in fields {
                open_images(value, &child(key))?;
            }
        }
        serde_json::Value::Array(values) => {
            for (index, value) in values.iter().enumerate() {
                open_images(value, &format!("{path}[{index}]"))?;
            }
        }
        _ => {}
    }
    Ok(())
}

/// Moves the run to `step` (default: the end), refusing steps beyond the run.
fn seek(run: &mut dyn Run, step: Option<usize>) -> Result<usize, Failure> {
    let total = run.total_steps();
    let step = step.unwrap_or(total);
    if step > total {
        return Err(usage(format!(
            "--step {step}: the run has only {total} steps"
        )));
    }
    run.seek(step);
    Ok(step)
}

fn print_json(value: &serde_json::Value, out: &mut dyn Write) -> Result<(), Failure> {
    let mut text = serde_json::to_string(value).context("serializing the result")?;
    text.push('\n');
    write_out(out, &text)
}

/// Writes to `out` (stdout for the binary); a reader that stops early (`| head`) ends the output
/// quietly.
fn write_out(out: &mut dyn Write, text: &str) -> Result<(), Failure> {
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(error) if error.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure::Other(
            anyhow::Error::new(error).context("writing to stdout"),
        )),
        _ => Ok(()),
    }
}

/// What an export draws besides the step: the GIF's frames and the tables.
struct Picture {
    from_step: usize,
    every_step: bool,
    frame_ms: u32,
    tables: bool,
}

impl Picture {
    fn scene(&self, run: &dyn Run) -> stepwise_core::Scene {
        if self.tables {
            run.scene_with_tables()
        } else {
            run.scene()
        }
    }
}

fn export(
    run: &mut dyn Run,
    step: usize,
    picture: &Picture,
    options: &RenderOptions,
    out: &Path,
) -> Result<(), Failure> {
    let Picture {
        from_step,
        every_step,
        frame_ms,
        ..
    } = *picture;
    let extension = out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    let bytes = match extension.as_str() {
        "png" => render_png(&picture.scene(run), options).map_err(|e| usage(e.to_string()))?,
        "svg" => render_svg(&picture.scene(run), options)
            .map_err(|e| usage(e.to_string()))?
            .into_bytes(),
        "gif" => {
            if from_step > step {
                return Err(usage(format!(
                    "--from-step {from_step} is after --step {step}"
                )));
            }
            let frames = gif_frames(run, from_step, step, every_step);
            if frames.len() > MAX_GIF_FRAMES {
                return Err(usage(format!(
                    "the animation would have {} frames, over the limit of {MAX_GIF_FRAMES}; \
                     choose a shorter range with --from-step and --step",
                    frames.len()
                )));
            }
            // The frames' count bounds the file; their size times their count bounds the work
            // (2,000 frames of a chart with its tables took two minutes).
            run.seek(from_step);
            let first = stepwise_render::render_rgba(&picture.scene(run), options)
                .map_err(|e| usage(e.to_string()))?;
            let pixels = u64::from(first.width()) * u64::from(first.height()) * frames.len() as u64;
            if pixels > MAX_GIF_PIXELS {
                return Err(usage(format!(
                    "the animation would draw {} frames of {} x {} pixels, over the limit of \
                     {} million pixels; choose a shorter range with --from-step and --step, or a \
                     smaller --scale",
                    frames.len(),
                    first.width(),
                    first.height(),
                    MAX_GIF_PIXELS / 1_000_000
                )));
            }
            let scenes: Vec<_> = frames
                .into_iter()
                .map(|frame| {
                    run.seek(frame);
                    picture.scene(run)
                })
                .collect();
            render_gif(&scenes, options, frame_ms).map_err(|e| usage(e.to_string()))?
        }
        _ => {
            return Err(usage(format!(
                "--out {}: the file name must end in .png, .svg or .gif",
                out.display()
            )));
        }
    };
    std::fs::write(out, bytes).with_context(|| format!("writing {}", out.display()))?;
    Ok(())
}

/// The steps drawn as GIF frames: the first, every milestone (or step) in between, and the last.
fn gif_frames(run: &dyn Run, from_step: usize, to_step: usize, every_step: bool) -> Vec<usize> {
    let mut frames = vec![from_step];
    if every_step {
        frames.extend(from_step + 1..=to_step);
    } else {
        frames.extend(
            run.milestones()
                .in_range(from_step + 1, to_step)
                .map(|(step, _)| step),
        );
        if frames.last() != Some(&to_step) {
            frames.push(to_step);
        }
    }
    frames
}
