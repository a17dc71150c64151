//! `ldc spaces`: every built-in space, its parameters, defaults and meaning.

use crate::output::write_json;
use crate::CliError;
use ldcurves::metric::CATALOGUE;
use serde_json::{json, Value};
use std::io::Write;

/// Arguments of `ldc spaces`.
#[derive(Debug, clap::Args)]
pub struct SpacesArgs {
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Run `ldc spaces`.
pub fn run(args: SpacesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    if args.json {
        let items: Vec<Value> = CATALOGUE
            .iter()
            .map(|s| {
                let params: Vec<Value> = s
                    .params
                    .iter()
                    .map(|p| json!({"name": p.name, "default": p.default, "meaning": p.meaning}))
                    .collect();
                json!({
                    "name": s.name,
                    "dim": s.dim,
                    "about": s.about,
                    "parametrisation": s.parametrisation,
                    "embedding": s.embedding,
                    "boundary": s.boundary,
                    "depends": s.depends.iter().map(|k| format!("p{}", k + 1)).collect::<Vec<_>>(),
                    "params": params,
                })
            })
            .collect();
        return write_json(out, &items);
    }
    for s in CATALOGUE {
        let spec: Vec<String> = s
            .params
            .iter()
            .map(|p| format!("{}={}", p.name, p.default))
            .collect();
        if spec.is_empty() {
            writeln!(out, "{} (dimension {})", s.name, s.dim)?;
        } else {
            writeln!(out, "{}:{} (dimension {})", s.name, spec.join(","), s.dim)?;
        }
        writeln!(out, "    {}", s.about)?;
        for p in s.params {
            writeln!(
                out,
                "    {:<4} default {:<5} {}",
                p.name, p.default, p.meaning
            )?;
        }
        writeln!(out, "    parameters: {}", s.parametrisation)?;
        writeln!(out, "    embedding:  {}", s.embedding)?;
        writeln!(out, "    boundary:   {}", s.boundary)?;
        writeln!(out, "    metric depends on: {}", s.depends_text())?;
        writeln!(out)?;
    }
    Ok(())
}
