// Moodle's cloze parser, ported: reads a Moodle XML quiz and parses each cloze question's
// text as qtype_multianswer_extract_question does (question/type/multianswer/
// questiontype.php), with Moodle's own regular expressions, then prints each question's
// fields: type, and per alternative its fraction, answer, margin and feedback text.
//
// Usage: node cloze.mjs quiz.xml   (prints JSON)
import { readFileSync } from "node:fs";

const FRACTION = "=|%(-?[0-9]+)%";
const ANSWER = ".+?(?<!\\\\|&|&amp;)(?=[~#}]|$)";
const FEEDBACK = ".*?(?<!\\\\)(?=[~}]|$)";
const ALTERNATIVE = "(" + FRACTION + ")?" + "(" + ANSWER + ")" + "(#(" + FEEDBACK + "))?";
const NUMBER = "-?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?)";
const NUMERICAL_ALTERNATIVE = "^(" + NUMBER + ")(:" + NUMBER + ")?$";
const TYPE_DEF =
  "(NUMERICAL|NM)|(MULTICHOICE|MC)|(MULTICHOICE_V|MCV)|(MULTICHOICE_H|MCH)|" +
  "(SHORTANSWER|SA|MW)|(SHORTANSWER_C|SAC|MWC)";
const START = "\\{([0-9]*):(" + TYPE_DEF + "):";
const ANSWER_REGEX = START + "(" + ALTERNATIVE + "(~" + ALTERNATIVE + ")*)\\}";
const NORM = 1, TYPE_NUMERICAL = 3, TYPE_MULTICHOICE = 4, ALTERNATIVES = 9;
const ALT_FRACTION = 1, ALT_PERCENT = 2, ALT_ANSWER = 3, ALT_FEEDBACK = 5;
const NUMERICAL_CORRECT = 1, NUMERICAL_MARGIN = 6;

// PHP's html_entity_decode($s, ENT_QUOTES, 'UTF-8'), for the entities a quiz may hold.
function decode(s) {
  const named = { amp: "&", lt: "<", gt: ">", quot: '"', apos: "'" };
  return s.replace(/&(#[0-9]+|#x[0-9a-fA-F]+|[a-z]+);/g, (m, e) => {
    if (e[0] === "#") {
      const code = e[1] === "x" ? parseInt(e.slice(2), 16) : parseInt(e.slice(1), 10);
      return String.fromCodePoint(code);
    }
    return e in named ? named[e] : m;
  });
}

function parse(text) {
  const fields = [];
  let question = text;
  for (let position = 1; ; position++) {
    const m = new RegExp(ANSWER_REGEX, "s").exec(question);
    if (!m) break;
    const field = {
      norm: m[NORM] === "" ? 1 : Number(m[NORM]),
      type: m[TYPE_NUMERICAL] ? "numerical" : m[TYPE_MULTICHOICE] ? "multichoice" : "other",
      answers: [],
    };
    let remaining = m[ALTERNATIVES];
    for (;;) {
      const a = new RegExp("~?" + ALTERNATIVE, "s").exec(remaining);
      if (!a) break;
      const alternative = {};
      if (a[ALT_FRACTION] === "=") alternative.fraction = 1;
      else if (a[ALT_PERCENT]) alternative.fraction = 0.01 * Number(a[ALT_PERCENT]);
      else alternative.fraction = 0;
      alternative.feedback =
        a[ALT_FEEDBACK] === undefined
          ? ""
          : decode(a[ALT_FEEDBACK]).split("\\}").join("}").split("\\#").join("#");
      const n =
        field.type === "numerical"
          ? new RegExp(NUMERICAL_ALTERNATIVE, "s").exec(a[ALT_ANSWER])
          : null;
      if (n) {
        alternative.answer = n[NUMERICAL_CORRECT];
        alternative.margin = n[NUMERICAL_MARGIN] === undefined ? 0 : n[NUMERICAL_MARGIN];
      } else {
        alternative.answer = decode(a[ALT_ANSWER]).split("\\}").join("}").split("\\#").join("#");
        alternative.numeric = false;
      }
      field.answers.push(alternative);
      const at = remaining.indexOf(a[0]);
      remaining = remaining.slice(at + a[0].length);
    }
    fields.push(field);
    const at = question.indexOf(m[0]);
    question = question.slice(0, at) + "{#" + position + "}" + question.slice(at + m[0].length);
  }
  return { fields, text: question };
}

const xml = readFileSync(process.argv[2], "utf8");
const questions = [];
const re = /<question type="cloze">\s*<name><text>([^<]*)<\/text><\/name>\s*<questiontext format="html"><text><!\[CDATA\[([\s\S]*?)\]\]><\/text>/g;
for (const q of xml.matchAll(re)) {
  questions.push({ name: q[1], ...parse(q[2]) });
}
process.stdout.write(JSON.stringify(questions));
