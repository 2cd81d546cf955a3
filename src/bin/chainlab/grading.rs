//! The subcommands that grade: `check` (an answer file against a chain), `variant` (a
//! student's numbers and answer key), `grade` (a class) and `test` (an exercise's own
//! `[[tests]]`).

use std::fs;

use chainlab::check::AnswerFile;
use chainlab::symbolic::{CheckOptions, SymbolicChain};

use crate::args::{
    CheckArgs, CheckFormat, GradeArgs, GradeFormat, TestArgs, TextOrJson, VariantArgs,
};
use crate::common::{
    json_text, load_exercise, load_model, report_error, warn_unseeded, write_stdout, Failure,
};

/// Checks an answer file; `Ok(true)` when every entry of every answer is correct.
pub(crate) fn check(args: &CheckArgs) -> Result<bool, Failure> {
    let chain = load_model(&args.model)?;
    let symbolic = SymbolicChain::new(&chain).map_err(|e| {
        Failure::Input(format!(
            "{}: the exact matrices cannot be computed, so answers cannot be checked: {e}",
            args.model.model
        ))
    })?;
    let shown = args.answers.display();
    let text = fs::read_to_string(&args.answers)
        .map_err(|e| Failure::Input(format!("{shown}: cannot read the file: {e}")))?;
    let file =
        AnswerFile::parse(&text, &chain).map_err(|e| Failure::Input(format!("{shown}: {e}")))?;
    let result = file.check(&chain, &symbolic, &CheckOptions::default());
    let model = chain.spec().name.as_str();
    let out = match args.format {
        CheckFormat::Text => result.to_text(model),
        CheckFormat::Json => {
            let mut json = serde_json::to_string_pretty(&result.to_json(model))
                .map_err(|e| Failure::Output(format!("cannot write the verdicts as JSON: {e}")))?;
            json.push('\n');
            json
        }
    };
    write_stdout(out.as_bytes())?;
    Ok(result.all_correct())
}

pub(crate) fn variant(args: &VariantArgs) -> Result<(), Failure> {
    use chainlab::exercise::grade::variant_json;
    let exercise = load_exercise(&args.exercise)?;
    warn_unseeded(&args.exercise, &exercise);
    let v = exercise
        .for_student(&args.student)
        .map_err(|e| Failure::Input(format!("{}: {e}", args.exercise.display())))?;
    let json = variant_json(&v).map_err(Failure::Evaluation)?;
    let out = match args.format {
        TextOrJson::Json => json_text(&json)?,
        TextOrJson::Text => {
            let mut out = format!(
                "{}: the variant of {} (seed {:016x})\n",
                exercise.title(),
                v.student,
                v.seed
            );
            if v.values.is_empty() {
                out.push_str("\nThe exercise has no [variants]: every student has its numbers.\n");
            } else {
                out.push_str("\nValues (SI):\n");
                for (field, x) in &v.values {
                    out.push_str(&format!("  {field} = {x}\n"));
                }
            }
            let key =
                chainlab::exercise::grade::answer_key(&v.exercise).map_err(Failure::Evaluation)?;
            if !key.is_empty() {
                out.push_str("\nAnswer key:\n");
                for (step, values) in key {
                    out.push_str(&format!("  {} (t = {} s):", step.name(), step.time));
                    if values.len() == 16 {
                        for row in values.chunks(4) {
                            let r: Vec<String> = row.iter().map(|x| format!("{x:.6}")).collect();
                            out.push_str(&format!("\n    [{}]", r.join(", ")));
                        }
                        out.push('\n');
                    } else {
                        let r: Vec<String> = values.iter().map(|x| format!("{x:.6}")).collect();
                        out.push_str(&format!(" [{}]\n", r.join(", ")));
                    }
                }
            }
            out
        }
    };
    write_stdout(out.as_bytes())
}

/// Grades answer files; `Ok(false)` when some file could not be graded.
pub(crate) fn grade(args: &GradeArgs) -> Result<bool, Failure> {
    let exercise = load_exercise(&args.exercise)?;
    warn_unseeded(&args.exercise, &exercise);
    let mut files = Vec::with_capacity(args.answers.len());
    let mut unread = Vec::new();
    for path in &args.answers {
        let name = path.display().to_string();
        match fs::read_to_string(path) {
            Ok(text) => files.push((name, text)),
            Err(e) => unread.push(chainlab::exercise::grade::FileProblem {
                file: name,
                message: format!("cannot read the file: {e}"),
            }),
        }
    }
    let mut class = chainlab::exercise::grade::grade_class(&exercise, &files).map_err(|e| {
        Failure::Input(format!(
            "{}: the exact matrices cannot be computed, so answers cannot be graded: {e}",
            args.exercise.display()
        ))
    })?;
    class.problems.splice(0..0, unread);
    let out = match args.format {
        GradeFormat::Text => class.to_text(exercise.title()),
        GradeFormat::Csv => class.to_csv(),
        GradeFormat::Json => json_text(&class.to_json())?,
    };
    write_stdout(out.as_bytes())?;
    let mut messages = String::new();
    for p in &class.problems {
        messages.push_str(&format!("chainlab: {}: {}\n", p.file, p.message));
    }
    for (student, files) in &class.repeated {
        messages.push_str(&format!(
            "chainlab: student {student} is in {} files: {}\n",
            files.len(),
            files.join(", ")
        ));
    }
    report_error(&messages);
    Ok(class.problems.is_empty())
}

/// Runs exercises' [[tests]]; `Ok(false)` when one differs.
pub(crate) fn test(args: &TestArgs) -> Result<bool, Failure> {
    let mut out = String::new();
    let mut all = true;
    let (mut passed, mut failed) = (0, 0);
    for path in &args.exercises {
        let shown = path.display();
        let exercise = load_exercise(path)?;
        warn_unseeded(path, &exercise);
        let outcomes = chainlab::exercise::grade::run_tests(&exercise)
            .map_err(|e| Failure::Input(format!("{shown}: {e}")))?;
        if outcomes.is_empty() {
            out.push_str(&format!("{shown}: no [[tests]]\n"));
            all = false;
            failed += 1;
            continue;
        }
        for o in outcomes {
            if o.passed() {
                passed += 1;
                out.push_str(&format!("ok     {shown}: {} (line {})\n", o.name, o.line));
            } else {
                failed += 1;
                all = false;
                out.push_str(&format!("FAILED {shown}: {} (line {})\n", o.name, o.line));
                for d in o.differences {
                    out.push_str(&format!("         {d}\n"));
                }
            }
        }
    }
    out.push_str(&format!("\n{passed} passed, {failed} failed\n"));
    write_stdout(out.as_bytes())?;
    Ok(all)
}
