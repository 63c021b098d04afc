//! `munav completions SHELL`: a completion script from `clap_complete`.

use clap::{Args, CommandFactory};
use clap_complete::Shell;

use super::{Cli, Refused};

/// `munav completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell, e.g. `bash` (install: `mkdir -p
    /// ~/.local/share/bash-completion/completions && munav completions
    /// bash > ~/.local/share/bash-completion/completions/munav`; fish:
    /// `munav completions fish > ~/.config/fish/completions/munav.fish`;
    /// zsh: a file `_munav` in a directory of `$fpath`).
    shell: Shell,
}

/// Prints the script on standard output.
pub fn completions(args: CompletionsArgs) -> Result<(), Refused> {
    let mut out = Vec::new();
    clap_complete::generate(args.shell, &mut Cli::command(), "munav", &mut out);
    super::write_out(&[&out])
}
