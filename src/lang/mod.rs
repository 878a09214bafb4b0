//! The two languages raysteps writes, and its own messages in them, as gettext gives a
//! command line its messages: each message is written in English in the code (`tr!`), and
//! the French catalogue (`messages.fr.toml`) maps that English text to its French. The
//! language of the messages is the thread's, started from the run's: the binary sets it
//! once for a run (threads started later take it), from
//! `--lang`, else the problem file's `lang`, else the environment's locale (as gettext
//! reads `LC_ALL`, `LC_MESSAGES`, `LANG` and `LANGUAGE`), else English. A library caller
//! that sets nothing gets English.
//!
//! A message's `{name}` is replaced by the value given under that name; any other brace is
//! text. A test checks that every message of the code has its French, with the same names.

use std::cell::Cell;
use std::collections::HashMap;
use std::fmt::Display;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU8, Ordering};

/// The language of a document, and of the messages.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum Lang {
    /// French.
    #[default]
    Fr,
    /// English.
    En,
}

impl Lang {
    /// Its code: `fr` or `en`.
    pub fn code(self) -> &'static str {
        match self {
            Lang::Fr => "fr",
            Lang::En => "en",
        }
    }

    /// The language of a locale name such as `fr_CA.UTF-8` or `en`, if raysteps writes it.
    pub fn of_locale(locale: &str) -> Option<Lang> {
        let code = locale.split(['_', '.', '@', '-']).next()?;
        match code.to_ascii_lowercase().as_str() {
            "fr" => Some(Lang::Fr),
            "en" => Some(Lang::En),
            _ => None,
        }
    }
}

/// The French catalogue's text.
pub const FRENCH: &str = include_str!("messages.fr.toml");

fn french() -> &'static HashMap<String, String> {
    static TABLE: OnceLock<HashMap<String, String>> = OnceLock::new();
    TABLE.get_or_init(|| toml::from_str(FRENCH).unwrap_or_default())
}

/// The messages' language, and whether the command line chose it (then a file's `lang`
/// does not change it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Messages {
    lang: Lang,
    chosen: bool,
}

/// The run's messages as the binary set them, for threads started later (a class's
/// documents drawn in parallel) to start from: 0 unset (English), else 1 + the language's
/// index, + 4 when the command line chose it.
static RUN: AtomicU8 = AtomicU8::new(0);

fn encode(m: Messages) -> u8 {
    let lang = match m.lang {
        Lang::Fr => 0,
        Lang::En => 1,
    };
    1 + lang + if m.chosen { 4 } else { 0 }
}

fn decode(code: u8) -> Messages {
    match code {
        0 => Messages {
            lang: Lang::En,
            chosen: false,
        },
        c => Messages {
            lang: if (c - 1) % 4 == 0 { Lang::Fr } else { Lang::En },
            chosen: c > 4,
        },
    }
}

thread_local! {
    static MESSAGES: Cell<Messages> = Cell::new(decode(RUN.load(Ordering::Relaxed)));
}

/// The language messages are written in on this thread.
pub fn current() -> Lang {
    MESSAGES.with(|m| m.get().lang)
}

/// Sets the run's messages' language, on this thread and for the threads it starts from
/// now on (`chosen`: the command line asked for it). For the binary, once.
pub fn set(lang: Lang, chosen: bool) {
    let m = Messages { lang, chosen };
    RUN.store(encode(m), Ordering::Relaxed);
    MESSAGES.with(|c| c.set(m));
}

/// The messages' language on this thread, and whether the command line chose it: for a
/// thread the command starts to take the same.
pub fn get() -> (Lang, bool) {
    MESSAGES.with(|m| {
        let m = m.get();
        (m.lang, m.chosen)
    })
}

/// Runs `f` with the messages in `lang` (`chosen`: the command line asked for it, so that
/// a file's own `lang` does not change it), then restores the language before.
pub fn in_lang<T>(lang: Lang, chosen: bool, f: impl FnOnce() -> T) -> T {
    let before = MESSAGES.with(|m| m.replace(Messages { lang, chosen }));
    let out = f();
    MESSAGES.with(|m| m.set(before));
    out
}

/// The language a problem file asks for, once read: it writes the rest of the run's
/// messages, unless the command line chose one.
pub fn file_asks(lang: Lang) {
    MESSAGES.with(|m| {
        if !m.get().chosen {
            let asked = Messages {
                lang,
                chosen: false,
            };
            m.set(asked);
            // The threads the run starts later write in it too.
            if RUN.load(Ordering::Relaxed) != 0 {
                RUN.store(encode(asked), Ordering::Relaxed);
            }
        }
    });
}

/// Takes on this thread the run's language as it stands now: the thread that reports on
/// the run's work (its time limit) writes in the language the problem file asked for on
/// the thread that read it.
pub fn follow_run() {
    MESSAGES.with(|m| m.set(decode(RUN.load(Ordering::Relaxed))));
}

/// The language of the environment's locale, as gettext finds it: the locale is the first
/// of `LC_ALL`, `LC_MESSAGES` and `LANG` that is set and not empty; in the C or POSIX
/// locale (or none) messages are English, whatever `LANGUAGE` says; otherwise the first
/// language of `LANGUAGE` ("fr:en") that raysteps writes, else the locale's own. `None`
/// for English by default: the C locale, or a language raysteps does not write.
pub fn of_environment(var: impl Fn(&str) -> Option<String>) -> Option<Lang> {
    let set = |name: &str| var(name).filter(|v| !v.is_empty());
    let locale = ["LC_ALL", "LC_MESSAGES", "LANG"]
        .iter()
        .find_map(|n| set(n))?;
    if locale == "C" || locale == "POSIX" || locale.starts_with("C.") {
        return None;
    }
    set("LANGUAGE")
        .and_then(|list| list.split(':').find_map(Lang::of_locale))
        .or_else(|| Lang::of_locale(&locale))
}

/// `message` in the thread's language, each `{name}` replaced by its value.
pub fn translate(message: &'static str, args: &[(&str, &dyn Display)]) -> String {
    let text = match current() {
        Lang::En => message,
        Lang::Fr => french().get(message).map_or(message, String::as_str),
    };
    let lang = current();
    let mut out = text.to_owned();
    for (name, value) in args {
        let value = value.to_string();
        out = out.replace(&format!("{{{name}}}"), &value);
        out = plurals(&out, name, &value, lang);
    }
    out
}

/// The plural forms of `text` for the value of `name`: `{name?one|many}` is `one` when the
/// number takes the singular in `lang` (1 in English; 0 and 1 in French), else `many` (a
/// value that is no integer takes `many`).
fn plurals(text: &str, name: &str, value: &str, lang: Lang) -> String {
    let open = format!("{{{name}?");
    let singular = value.parse::<u64>().is_ok_and(|n| match lang {
        Lang::En => n == 1,
        Lang::Fr => n <= 1,
    });
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(&open) {
        let after = &rest[at + open.len()..];
        let Some(close) = after.find('}') else {
            break;
        };
        let (one, many) = after[..close]
            .split_once('|')
            .unwrap_or((&after[..close], ""));
        out.push_str(&rest[..at]);
        out.push_str(if singular { one } else { many });
        rest = &after[close + 1..];
    }
    out.push_str(rest);
    out
}

/// The candidate a misspelt `word` most likely meant, for a "did you mean" hint: the
/// nearest by edits (an insertion, a deletion, a change or two neighbours swapped), when it
/// is within a third of the word's length (at least one edit), case aside.
pub fn did_you_mean<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let word: Vec<char> = word.to_lowercase().chars().collect();
    let limit = (word.len() / 3).max(1);
    candidates
        .iter()
        .map(|c| {
            (
                edits(&word, &c.to_lowercase().chars().collect::<Vec<_>>()),
                *c,
            )
        })
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// The optimal string alignment distance between `a` and `b`.
fn edits(a: &[char], b: &[char]) -> usize {
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            d[i][j] = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d[i][j] = d[i][j].min(d[i - 2][j - 2] + 1);
            }
        }
    }
    d[a.len()][b.len()]
}

/// A message in the thread's language: `tr!("the {what} is empty", what)` or
/// `tr!("found {count}", count = items.len())`; `{count?vertex|vertices}` is the word
/// the number takes in the message's language.
#[macro_export]
macro_rules! tr {
    (@value $name:ident $value:expr) => {
        $value
    };
    (@value $name:ident) => {
        $name
    };
    ($message:literal) => {
        $crate::lang::translate($message, &[])
    };
    ($message:literal, $($name:ident $(= $value:expr)?),+ $(,)?) => {
        $crate::lang::translate(
            $message,
            &[$((
                stringify!($name),
                &$crate::tr!(@value $name $($value)?) as &dyn ::std::fmt::Display,
            )),+],
        )
    };
}

/// " (did you mean `name`?)" in the thread's language, when a candidate is near `word`;
/// nothing otherwise.
pub fn hint(word: &str, candidates: &[&str]) -> String {
    did_you_mean(word, candidates)
        .map_or_else(String::new, |name| tr!(" (did you mean `{name}`?)", name))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_runs_language_survives_its_encoding() {
        for lang in [Lang::Fr, Lang::En] {
            for chosen in [false, true] {
                let m = Messages { lang, chosen };
                assert_eq!(decode(encode(m)), m);
            }
        }
        assert_eq!(decode(0).lang, Lang::En);
    }

    #[test]
    fn a_misspelt_word_meets_the_word_it_meant() {
        let keys = ["origin", "direction", "ray", "scale", "rotate", "translate"];
        assert_eq!(did_you_mean("orign", &keys), Some("origin"));
        assert_eq!(did_you_mean("rya", &keys), Some("ray"));
        assert_eq!(did_you_mean("Scale", &keys), Some("scale"));
        assert_eq!(did_you_mean("rotaet", &keys), Some("rotate"));
        assert_eq!(did_you_mean("colour", &keys), None);
        // A short word is one edit from many: only one edit is allowed.
        assert_eq!(did_you_mean("xy", &keys), None);
    }
}
