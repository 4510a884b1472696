//! The desktop's file dialogs: where they open, what they may do, and an optional folder they may
//! not leave.
//!
//! The app opens one image or saves one export, so its dialogs neither rename nor make folders
//! (that is the file manager's work, and a stray click in front of a room must not rename anyone's
//! folder). The event fuzz test drives the whole app with random clicks and typing: before these
//! limits it renamed a source folder of this crate through the dialog's Rename button. The fuzz
//! also confines the dialogs to a scratch folder, so that no export it saves lands anywhere else.

use std::path::{Component, Path, PathBuf};

/// How the app's file dialogs are made.
#[derive(Debug, Clone, Default)]
pub struct Dialogs {
    /// The folder the dialogs open in and every chosen file must lie in (`None`: anywhere, the
    /// dialogs opening in the current folder).
    confined_to: Option<PathBuf>,
}

impl Dialogs {
    /// Dialogs that open in `folder` and accept only files inside it.
    pub fn confined_to(folder: PathBuf) -> Self {
        Self {
            confined_to: Some(folder),
        }
    }

    fn start(&self) -> Option<PathBuf> {
        self.confined_to
            .clone()
            .or_else(|| std::env::current_dir().ok())
    }

    /// A dialog to open one file that `filter` accepts.
    pub fn open_file(&self, filter: egui_file::Filter<PathBuf>) -> egui_file::FileDialog {
        egui_file::FileDialog::open_file(self.start())
            .show_files_filter(filter)
            .show_rename(false)
            .show_new_folder(false)
    }

    /// A dialog to save one file, offering `name`.
    pub fn save_file(&self, name: &str) -> egui_file::FileDialog {
        egui_file::FileDialog::save_file(self.start())
            .default_filename(name)
            .show_rename(false)
            .show_new_folder(false)
    }

    /// Whether a chosen `path` may be read or written: anywhere, or inside the confining folder
    /// (its own components, no `..` that could climb out of it).
    pub fn allows(&self, path: &Path) -> bool {
        self.confined_to.as_ref().is_none_or(|folder| {
            path.starts_with(folder)
                && path
                    .components()
                    .all(|component| !matches!(component, Component::ParentDir))
        })
    }

    /// The message for a chosen `path` that [`Dialogs::allows`] refuses.
    pub fn refusal(&self, path: &Path) -> String {
        let folder = self
            .confined_to
            .as_ref()
            .map_or_else(String::new, |folder| folder.display().to_string());
        format!(
            "{} is outside {folder}, where files are kept",
            path.display()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn confined_dialogs_allow_only_paths_inside_their_folder() {
        let dialogs = Dialogs::confined_to(PathBuf::from("/tmp/scratch"));
        assert!(dialogs.allows(Path::new("/tmp/scratch/a.png")));
        assert!(dialogs.allows(Path::new("/tmp/scratch/sub/a.png")));
        assert!(!dialogs.allows(Path::new("/tmp/scratch/../elsewhere/a.png")));
        assert!(!dialogs.allows(Path::new("/tmp/scratched/a.png")));
        assert!(!dialogs.allows(Path::new("/work/Cargo.toml")));
        assert!(Dialogs::default().allows(Path::new("/work/Cargo.toml")));
    }
}
