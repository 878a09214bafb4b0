//! `accuracy`: the float modes measured against exact on one problem, a built-in suite or random problems, as a table or JSON.

use super::*;
use crate::accuracy;

pub(super) fn run(args: cli::AccuracyArgs) -> Result<(), Failure> {
    let cli::AccuracyArgs {
        file,
        suite,
        random,
        seed,
        family,
        format,
        plot,
        force,
    } = args;
    if let Some(count) = random {
        let family = match family {
            cli::FamilyArg::Teacher => accuracy::random::Family::Teacher,
            cli::FamilyArg::Extreme => accuracy::random::Family::Extreme,
            cli::FamilyArg::All => accuracy::random::Family::All,
        };
        let report = accuracy::random::run(count as usize, seed, family);
        if let Some(path) = &plot {
            let svg = report.plot_svg();
            let (dir, name) = split_path(path, "plot.svg");
            write_all(&dir, "accuracy", &[(name, svg.as_bytes())], force, &[])?;
        }
        match format {
            cli::TableFormat::Md => say!("{}", report.markdown()),
            cli::TableFormat::Json => {
                let json = crate::contract::Versioned::new(&report)
                    .pretty()
                    .map_err(|e| internal(e.to_string()))?;
                say_raw!("{json}");
            }
        }
        return Ok(());
    }
    let budget = Duration::from_millis(60);
    let tables = match suite.as_deref() {
        None => {
            let (problem, stem, shown) = load(file.as_deref())?;
            let table = accuracy::measure(&stem, &problem, budget)
                .map_err(|e| bad_input(format!("{shown}: {e}")))?;
            vec![table]
        }
        Some(name) => accuracy::run_suite(name, budget).map_err(bad_input)?,
    };
    if let Some(path) = &plot {
        let svg = accuracy::distance_plot().map_err(bad_input)?;
        let (dir, name) = split_path(path, "plot.svg");
        write_all(&dir, "accuracy", &[(name, svg.as_bytes())], force, &[])?;
    }
    match format {
        cli::TableFormat::Md => {
            for t in &tables {
                say!("{}", t.markdown());
            }
        }
        cli::TableFormat::Json => {
            let json = crate::contract::Versioned::new(accuracy::Tables { tables })
                .pretty()
                .map_err(|e| internal(e.to_string()))?;
            say_raw!("{json}");
        }
    }
    Ok(())
}
