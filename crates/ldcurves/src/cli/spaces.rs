//! `ldc spaces`: every built-in space, its parameters, defaults and meaning.

use super::output::{json_number, json_string};
use super::CliError;
use ldc_metric::CATALOGUE;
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
        let items: Vec<String> = CATALOGUE
            .iter()
            .map(|s| {
                let params: Vec<String> = s
                    .params
                    .iter()
                    .map(|p| {
                        format!(
                            "{{\"name\": {}, \"default\": {}, \"meaning\": {}}}",
                            json_string(p.name),
                            json_number(p.default),
                            json_string(p.meaning)
                        )
                    })
                    .collect();
                format!(
                    "{{\"name\": {}, \"dim\": {}, \"about\": {}, \"parametrisation\": {}, \"embedding\": {}, \"boundary\": {}, \"params\": [{}]}}",
                    json_string(s.name),
                    json_string(s.dim),
                    json_string(s.about),
                    json_string(s.parametrisation),
                    json_string(s.embedding),
                    json_string(s.boundary),
                    params.join(", ")
                )
            })
            .collect();
        writeln!(out, "[{}]", items.join(", "))?;
        return Ok(());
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
        writeln!(out)?;
    }
    Ok(())
}
