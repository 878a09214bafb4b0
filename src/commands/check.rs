//! `check`: a student's answers file judged against a problem, the report printed; exit status 1 when a step is wrong.

use super::*;
use crate::class::check;

pub(super) fn run(args: cli::CheckArgs) -> Result<(), Failure> {
    let cli::CheckArgs {
        problem,
        answers,
        judging,
        lang,
        format,
        reveal,
    } = args;
    let (input, _, _) = load_input(Some(&problem))?;
    let (text, shown) = read_input(&answers, "answers file")?;
    let lang = lang.or(input.lang()).unwrap_or_default();
    let report = check::check_input(&input, &text, &shown, judging.judging(), lang)
        .map_err(problem_failure)?;
    match format {
        ReportFormat::Text => {
            let t = document::strings(lang, None)?;
            say_raw!("{}", terminal_lines(&report.to_text(&t, &shown, reveal)));
        }
        ReportFormat::Json => {
            let json = crate::contract::Versioned::new(&report)
                .pretty()
                .map_err(|e| internal(e.to_string()))?;
            say_raw!("{json}");
        }
    }
    if report.all_correct() {
        Ok(())
    } else {
        Err(Failure::new(crate::status::WRONG, String::new()))
    }
}
