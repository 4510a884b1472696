//! The player: the commands that move through a run, and the bar of buttons, counter, speed and
//! scrub slider.

use egui::{RichText, Ui};
use stepwise_core::Run;

use super::{Command, StepwiseApp};
use crate::settings::SPEED_RANGE;

impl StepwiseApp {
    /// Carries out a player command.
    pub fn command(&mut self, command: Command) {
        match command {
            Command::TogglePlay => self.toggle_play(),
            Command::Faster => self.settings.faster(),
            Command::Slower => self.settings.slower(),
            Command::TogglePresenter => self.toggle_presenter(),
            Command::ToggleHelp => self.show_help = !self.show_help,
            Command::Escape => {
                self.show_help = false;
                self.export.open = false;
                self.notice = None;
            }
            Command::Step
            | Command::Back
            | Command::NextMilestone
            | Command::PreviousMilestone
            | Command::NextPhase
            | Command::PreviousPhase
            | Command::Home
            | Command::End => {
                if matches!(
                    command,
                    Command::Back
                        | Command::Home
                        | Command::PreviousMilestone
                        | Command::PreviousPhase
                ) {
                    self.playing = false;
                }
                if let Some(run) = self.view_mut().run_mut() {
                    let here = run.step_index();
                    let target = match command {
                        Command::Step => here + 1,
                        Command::Back => here.saturating_sub(1),
                        Command::NextMilestone => run.next_milestone().unwrap_or(run.total_steps()),
                        Command::PreviousMilestone => run.previous_milestone(),
                        Command::NextPhase => run
                            .milestones()
                            .next_phase_after(here)
                            .unwrap_or(run.total_steps()),
                        Command::PreviousPhase => {
                            run.milestones().previous_phase_before(here).unwrap_or(0)
                        }
                        Command::Home => 0,
                        _ => run.total_steps(),
                    };
                    run.seek(target);
                }
            }
        }
    }

    /// The player's buttons, in the order of the run: first step, back by phase, milestone and
    /// step, play, then forward likewise.
    fn player_buttons_ui(&self, ui: &mut Ui, narrow: bool, commands: &mut Vec<Command>) {
        let mut button = |ui: &mut Ui, text: &str, hint: &str, command: Command| {
            if ui.button(text).on_hover_text(hint).clicked() {
                commands.push(command);
            }
        };
        // Short labels where room is short; the hover text names each in full.
        let [previous_phase, previous, back, next, next_phase, end] = if narrow {
            ["⇇", "«", "‹", "»", "⇉", "⇥"]
        } else {
            [
                "⇇ Phase",
                "Previous milestone",
                "Step back",
                "Next milestone",
                "Phase ⇉",
                "Run to end",
            ]
        };
        button(ui, "Reset", "First step (Home)", Command::Home);
        button(
            ui,
            previous_phase,
            "Previous phase: polygon, region, pass (Ctrl+Left, Shift+PageUp)",
            Command::PreviousPhase,
        );
        button(
            ui,
            previous,
            "Previous milestone (Shift+Left)",
            Command::PreviousMilestone,
        );
        button(ui, back, "Step back (Left, PageUp)", Command::Back);
        let play = if self.playing { "Pause" } else { "Play" };
        button(ui, play, "P", Command::TogglePlay);
        button(ui, "Step", "Right, PageDown, Space", Command::Step);
        button(
            ui,
            next,
            "Next milestone (Shift+Right)",
            Command::NextMilestone,
        );
        button(
            ui,
            next_phase,
            "Next phase: polygon, region, pass (Ctrl+Right, Shift+PageDown)",
            Command::NextPhase,
        );
        button(ui, end, "Run to end (End)", Command::End);
    }

    pub(super) fn player_ui(&mut self, ui: &mut Ui) {
        let Some((here, total)) = self
            .view()
            .run()
            .map(|run| (run.step_index(), run.total_steps()))
        else {
            ui.label("No run: the input is invalid.");
            return;
        };
        let mut commands = Vec::new();
        let mut stop_building = false;
        ui.add_space(4.0);
        // Wrapped: on a narrow window or a small projector the controls take a second row
        // instead of being cut at the right.
        let narrow = ui.available_width() < 900.0;
        ui.horizontal_wrapped(|ui| {
            self.player_buttons_ui(ui, narrow, &mut commands);
            ui.separator();
            ui.label(
                RichText::new(format!("{here} / {total}"))
                    .monospace()
                    .strong(),
            );
            ui.separator();
            if let Some(built) = self.view().building() {
                ui.spinner();
                ui.label(format!("building run: {} steps", thousands(built)));
                if ui
                    .button("Cancel")
                    .on_hover_text("Stop building: the run ends where it is")
                    .clicked()
                {
                    stop_building = true;
                }
                ui.separator();
            }
            ui.add(
                egui::Slider::new(&mut self.settings.speed, SPEED_RANGE)
                    .logarithmic(true)
                    .text("steps/s")
                    .max_decimals(1),
            );
        });
        let mut scrub = here;
        ui.spacing_mut().slider_width = (ui.available_width() - 60.0).max(100.0);
        let slider = ui.add(
            egui::Slider::new(&mut scrub, 0..=total)
                .show_value(false)
                .text("scrub"),
        );
        if let Some(run) = self.view().run() {
            milestone_ticks_ui(ui, slider.rect, run, total);
        }
        ui.add_space(4.0);
        for command in commands {
            self.command(command);
        }
        if stop_building && let Some(notice) = self.view_mut().stop_building() {
            self.notice = Some(notice);
        }
        if scrub != here
            && let Some(run) = self.view_mut().run_mut()
        {
            run.seek(scrub);
        }
    }
}

/// Small ticks under the scrub slider at the milestones (thinned out when there are many).
fn milestone_ticks_ui(ui: &Ui, rect: egui::Rect, run: &dyn Run, total: usize) {
    if total == 0 {
        return;
    }
    let painter = ui.painter();
    let color = ui.visuals().weak_text_color();
    let width = rect.width().max(1.0);
    let mut last_x = f32::NEG_INFINITY;
    for (step, _) in run.milestones().in_range(1, total) {
        let x = rect.left() + width * step as f32 / total as f32;
        // At most one tick every 3 points keeps a million milestones cheap.
        if x - last_x >= 3.0 {
            painter.line_segment(
                [
                    egui::pos2(x, rect.bottom() - 3.0),
                    egui::pos2(x, rect.bottom() + 2.0),
                ],
                egui::Stroke::new(1.0, color),
            );
            last_x = x;
        }
    }
}

/// `1234567` as `1,234,567`.
fn thousands(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn thousands_are_grouped() {
        assert_eq!(super::thousands(0), "0");
        assert_eq!(super::thousands(999), "999");
        assert_eq!(super::thousands(1000), "1,000");
        assert_eq!(super::thousands(1_234_567), "1,234,567");
    }
}
