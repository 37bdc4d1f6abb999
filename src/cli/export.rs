//! `isocaster export`: the designed base as MJCF or URDF (SPEC 12).

use std::path::Path;

use isocaster::error::{InputError, Result};
use isocaster::export::{self, Base, Format};

use super::args::{ExportArgs, ExportFormat};
use super::{claim_out, load, print_stdout, to_json};

/// `isocaster export FILE [--format mjcf|urdf] [-o DIR] [--case NAME]`.
pub(crate) fn run(a: &ExportArgs) -> Result<()> {
    let (_, mut d) = load(&a.file)?;
    // With load cases the design's physical model is the first case's; --case
    // picks another (SPEC 11.4, 12).
    if let Some(case) = &a.case {
        let cases = d.model.cases();
        let Some(c) = cases.iter().find(|c| &c.name == case) else {
            let names: Vec<String> = cases.iter().map(|c| format!("{:?}", c.name)).collect();
            let msg = if names.is_empty() {
                format!("--case {case:?}: the file has no load cases")
            } else {
                format!(
                    "--case {case:?} names no case (the cases: {})",
                    names.join(", ")
                )
            };
            return Err(
                InputError::new(&a.file, "load_cases", isocaster::format::printable(&msg)).into(),
            );
        };
        d = d.with_case(c);
    }
    let base = Base::of(&d, &a.file)?;
    let format = match a.format {
        ExportFormat::Mjcf => Format::Mjcf,
        ExportFormat::Urdf => Format::Urdf,
    };
    let (dir, _owned) = claim_out(a.out.as_deref(), Path::new("results").join(&d.name))?;
    export::write_files(&base, format, &dir)?;
    let summary = export::Summary::of(&base, format, &dir);
    if a.json {
        print_stdout(&to_json(&summary)?)?;
    } else if !a.quiet {
        print_stdout(&summary.text())?;
    }
    Ok(())
}
