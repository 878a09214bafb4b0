// The exercise page's judgement: the same rules as `raysteps check`, from the same answer
// key (src/class/check/answer.rs reads the values, src/class/check/key.rs judges them);
// the corpus test runs the same answers through both and requires the same verdicts.
// The one difference: an exact expression is evaluated in floating point here and is
// right within 10⁻⁹ of its margin, where the checker compares it exactly.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("raysteps-key").textContent);
  const key = data.key;
  // When a step's expected value shows (`--reveal`): never; after `tries` tries of the
  // step that are not right, or once the correction is open; or always.
  const policy = data.reveal;
  const tries = {};
  let correctionOpen = false;
  function showsValue(step) {
    if (policy.mode === "never") return false;
    if (policy.mode === "always" || correctionOpen) return true;
    return (tries[step] || 0) >= policy.tries;
  }
  const say = data.strings;
  // answer.rs `NO_HIT_WORDS`.
  const NO_HIT_WORDS = [
    "none", "aucune", "aucun", "no", "non", "∅", "ø", "{}", "pas de solution", "aucune solution",
    "no solution", "pas de racine", "aucune racine", "aucune intersection",
    "pas d'intersection", "pas d’intersection", "no intersection", "no hit", "rien", "nothing",
    "false", "faux",
  ];
  // answer.rs `no_hit_with_reason`: "aucune (Δ < 0)", "none: Δ < 0", "pas de solution car Δ < 0".
  function noHitWithReason(lower) {
    return NO_HIT_WORDS.some((w) => {
      if ([...w].length < 2 || !lower.startsWith(w)) return false;
      const rest = lower.slice(w.length).trimStart();
      return /^[(:,;—–-]/.test(rest) ||
        ["car ", "because ", "since ", "puisque ", "parce "].some((c) => rest.startsWith(c));
    });
  }
  // answer.rs `YES_WORDS`.
  const YES_WORDS = ["yes", "oui", "true", "vrai", "hit"];

  // answer.rs `bare`: a value without a leading ≈, ~ or =, a step's name before = or ≈, a space
  // after a leading minus, ÷ for a division.
  function bare(text) {
    let t = text.trim();
    const eq = t.search(/[=≈]/);
    if (eq > 0) {
      const name = t.slice(0, eq).trim();
      if (/^\p{L}[\p{L}\p{N}_. ']*$/u.test(name)) t = t.slice(eq + 1).trim();
    }
    t = t.replace(/^[≈~=]+/, "").trim();
    t = t.replace(/^([−-])\s+/, "$1");
    return t.split("÷").join("/");
  }

  // answer.rs `split_vector`: a vector typed in one box, as its n items, or null.
  function splitVector(text, n) {
    const inner = text.trim().replace(/^[(\[{]+/, "").replace(/[)\]}]+$/, "").trim();
    let parts;
    if (inner.includes(";")) parts = inner.split(";").map((p) => p.trim());
    else {
      const bySpace = inner
        .split(/\s+/)
        .map((p) => p.replace(/,+$/, ""))
        .filter((p) => p !== "");
      parts = bySpace.length === n ? bySpace : inner.split(",").map((p) => p.trim());
    }
    return parts.length === n && parts.every((p) => p !== "") ? parts : null;
  }
  const RANK = { right: 0, rounded: 1, wrong: 2, unreadable: 3 };

  // answer.rs `figures`: significant figures of a decimal literal.
  function figures(literal) {
    const mantissa = literal.replace(/^[+-]+/, "").split(/[eE]/)[0];
    const digits = mantissa.replace(/[^0-9]/g, "").replace(/^0+/, "");
    return Math.max(digits.length, 1);
  }

  // answer.rs `as_decimal`: a decimal with a point or a comma, or an exponent.
  function asDecimal(text) {
    const t = text.trim().split("−").join("-").split(",").join(".");
    const cut = t.search(/[eE]/);
    const mantissa = cut < 0 ? t : t.slice(0, cut);
    const exponent = cut < 0 ? null : t.slice(cut + 1);
    const body = /^[+-]/.test(mantissa) ? mantissa.slice(1) : mantissa;
    const dot = body.indexOf(".");
    const int = dot < 0 ? body : body.slice(0, dot);
    const frac = dot < 0 ? null : body.slice(dot + 1);
    if (frac === null && exponent === null) return null;
    const digits = (s) => /^[0-9]*$/.test(s);
    const f = frac === null ? "" : frac;
    const exponentOk =
      exponent === null || /^[0-9]+$/.test(exponent.replace(/^[+-]/, ""));
    if (int === "" && f === "") return null;
    return digits(int) && digits(f) && exponentOk ? t : null;
  }

  // answer.rs `as_expression`: √, −, ×, · in raysteps' syntax, ** for ^, a power ½ a root.
  function asExpression(text) {
    const chars = Array.from(text.trim());
    let out = "";
    for (let i = 0; i < chars.length; i++) {
      const c = chars[i];
      if (c === "−") out += "-";
      else if (c === "×" || c === "·") out += "*";
      else if (c === "*" && chars[i + 1] === "*") {
        i++;
        out += "^";
      } else if (c === "√") {
        if (/[0-9)]$/.test(out)) out += "*";
        out += "sqrt";
        if (chars[i + 1] !== "(") {
          out += "(";
          while (i + 1 < chars.length && /[A-Za-z0-9.]/.test(chars[i + 1])) {
            out += chars[++i];
          }
          out += ")";
        }
      } else out += c;
    }
    return halfPowers(out);
  }

  // answer.rs `half_powers`: B^(1/2), B^0.5, B^(0.5), B^½ as sqrt(B).
  function halfPowers(text) {
    const HALVES = ["^(1/2)", "^(0.5)", "^0.5", "^½", "^(½)"];
    for (;;) {
      let at = -1;
      let len = 0;
      for (const h of HALVES) {
        const i = text.indexOf(h);
        if (i >= 0 && (at < 0 || i < at || (i === at && h.length < len))) {
          at = i;
          len = h.length;
        }
      }
      if (at < 0 || /^[0-9]/.test(text.slice(at + len))) return text;
      const head = text.slice(0, at);
      let start;
      if (head.endsWith(")")) {
        let depth = 0;
        let open = -1;
        for (let i = head.length - 1; i >= 0; i--) {
          if (head[i] === ")") depth++;
          else if (head[i] === "(") {
            depth--;
            if (depth === 0) {
              open = i;
              break;
            }
          }
        }
        if (open < 0) return text;
        const name = /[A-Za-z]+$/.exec(head.slice(0, open));
        start = name ? open - name[0].length : open;
      } else {
        const digits = /[0-9.]+$/.exec(head);
        if (!digits) return text;
        start = at - digits[0].length;
      }
      text = text.slice(0, start) + "sqrt(" + text.slice(start, at) + ")" + text.slice(at + len);
    }
  }

  // answer.rs `split_unit_vectors`: "7√2/10 i + √2/10 j" as its three components, or null.
  function splitUnitVectors(text) {
    const terms = [];
    let current = "";
    let depth = 0;
    for (const c of Array.from(text.trim())) {
      const operatorBefore = /[*/^(×·eE]$/.test(current.trimEnd());
      if (c === "(") depth++;
      else if (c === ")") {
        if (depth === 0) return null;
        depth--;
      } else if ((c === "+" || c === "-" || c === "−") && depth === 0 && current.trim() !== "" && !operatorBefore) {
        terms.push(current);
        current = "";
      }
      current += c;
    }
    terms.push(current);
    const out = [null, null, null];
    const UNITS = [["i", 0], ["j", 1], ["k", 2], ["î", 0], ["ĵ", 1], ["k̂", 2]];
    for (const raw of terms) {
      const term = raw.trim();
      const unit = UNITS.find(([u]) => term.endsWith(u));
      if (!unit) return null;
      let coefficient = term.slice(0, term.length - unit[0].length).trimEnd();
      if (/\p{L}$/u.test(coefficient)) return null;
      coefficient = coefficient.replace(/[*·×]+$/, "").trim();
      const compact = coefficient.split("−").join("-").replace(/ /g, "");
      if (compact === "" || compact === "+") coefficient = "1";
      else if (compact === "-") coefficient = "-1";
      else coefficient = coefficient.replace(/^\++/, "").trim();
      if (out[unit[1]] !== null) return null;
      out[unit[1]] = coefficient;
    }
    return out.map((c) => (c === null ? "0" : c));
  }

  // exact/parse.rs's grammar, evaluated in floating point; null when it does not read
  // (or divides by zero, or takes the root of a negative number).
  function evaluate(text) {
    const s = text;
    let pos = 0;
    let depth = 0;
    const space = () => {
      while (pos < s.length && /\s/.test(s[pos])) pos++;
    };
    const eat = (c) => {
      space();
      if (s[pos] === c) {
        pos++;
        return true;
      }
      return false;
    };
    const fail = () => {
      throw new Error("unreadable");
    };
    function expr() {
      if (++depth > 64) fail();
      let v = term();
      for (;;) {
        if (eat("+")) v += term();
        else if (eat("-")) v -= term();
        else break;
      }
      depth--;
      return v;
    }
    function term() {
      let v = unary();
      for (;;) {
        if (eat("*")) v *= unary();
        else if (eat("/")) {
          const d = unary();
          if (d === 0) fail();
          v /= d;
        } else break;
      }
      return v;
    }
    function unary() {
      if (eat("-")) return -unary();
      if (eat("+")) return unary();
      return power();
    }
    function power() {
      const base = atom();
      if (!eat("^")) return base;
      space();
      let sign = 1;
      if (s[pos] === "-" || s[pos] === "+") sign = s[pos++] === "-" ? -1 : 1;
      const m = /^[0-9]+/.exec(s.slice(pos));
      if (!m) fail();
      pos += m[0].length;
      const e = sign * Number(m[0]);
      if (base === 0 && e < 0) fail();
      return Math.pow(base, e);
    }
    function atom() {
      space();
      if (s.startsWith("sqrt", pos)) {
        pos += 4;
        if (!eat("(")) fail();
        const v = expr();
        if (!eat(")")) fail();
        if (v < 0) fail();
        return Math.sqrt(v);
      }
      if (eat("(")) {
        const v = expr();
        if (!eat(")")) fail();
        return v;
      }
      const m = /^([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?/.exec(s.slice(pos));
      if (!m) fail();
      pos += m[0].length;
      return Number(m[0]);
    }
    try {
      space();
      if (pos >= s.length) return null;
      const v = expr();
      space();
      return pos === s.length && Number.isFinite(v) ? v : null;
    } catch (e) {
      return null;
    }
  }

  // answer.rs `read_value`.
  // answer.rs `unit_of`: a number with a unit after it ("1,735 s"), the number and the
  // unit; null when the text does not end so.
  function unitOf(written) {
    const m = /^(.*?)\s*([\p{L}µ°][\p{L}µ°²³/.]*)$/u.exec(written.trim());
    if (!m) return null;
    const [number, unit] = [m[1].trimEnd(), m[2]];
    const last = number.slice(-1);
    if ([...unit].length > 12 || unit.toLowerCase().startsWith("sqrt")) return null;
    if (!/[0-9)]/.test(last)) return null;
    const g = readValue(number);
    return ["unreadable", "no_hit", "yes"].includes(g.kind) ? null : { number: number, unit: unit };
  }

  function readValue(written) {
    const withUnit = unitOf(written);
    if (withUnit) return Object.assign(readValue(withUnit.number), { unit: withUnit.unit });
    const lower = written.trim().replace(/\.$/, "").toLowerCase();
    if (NO_HIT_WORDS.includes(lower) || noHitWithReason(lower)) return { kind: "no_hit" };
    if (YES_WORDS.includes(lower)) return { kind: "yes" };
    const text = bare(written);
    // An exact value and its decimal together, "3 − 2√10/5 ≈ 1,735": both judged.
    const approx = text.lastIndexOf("≈");
    if (approx > 0 && text.slice(0, approx).trim() !== "") {
      const left = readValue(text.slice(0, approx));
      const right = readValue(text.slice(approx + 1));
      if (left.kind === "exact" && right.kind === "decimal") {
        // Read as the exact value everywhere (as answer.rs `Given::to_f64`), judged as both.
        return { kind: "exact", value: left.value, both: right };
      }
    }
    const decimal = asDecimal(text);
    if (decimal !== null && Number.isFinite(Number(decimal))) {
      return { kind: "decimal", value: Number(decimal), figures: figures(decimal) };
    }
    const v = evaluate(asExpression(text));
    return v === null ? { kind: "unreadable", text: written } : { kind: "exact", value: v };
  }

  // answer.rs `rgb8_agrees`: an 8-bit channel is the value × 255 rounded, either way at a half.
  function rgb8Agrees(byte, value) {
    return Number.isFinite(value) && Math.abs(byte - Math.min(Math.max(value, 0), 1) * 255) <= 0.5 + 1e-9;
  }

  // A value as the page read it: a number to 4 significant figures with the page's
  // decimal mark, "none", yes, or an 8-bit channel.
  function shownAs(g) {
    switch (g.kind) {
      case "exact":
      case "decimal": {
        // A decimal with the figures typed; an expression's value, about, to 4 figures.
        const about = g.kind === "exact" && !Number.isInteger(g.value);
        const text = Number.isInteger(g.value)
          ? String(g.value)
          : g.kind === "decimal" && g.figures <= 15
            ? g.value.toPrecision(g.figures)
            : String(Number(g.value.toPrecision(4)));
        return (about ? "≈ " : "") + text.replace("-", "−").replace(".", say.decimal_mark);
      }
      case "no_hit":
        return say.exercise_read_none;
      case "yes":
        return say.moodle_yes;
      case "rgb8":
        return String(g.value) + "/255";
      default:
        return "?";
    }
  }

  // key.rs `KeyValue::judge`.
  function judgeValue(given, expected) {
    // An exact value and its decimal together: the worse verdict of the two.
    if (given.both) {
      const a = judgeValue({ kind: "exact", value: given.value }, expected);
      const b = judgeValue(given.both, expected);
      return RANK[a] >= RANK[b] ? a : b;
    }
    switch (given.kind) {
      case "rgb8":
        return rgb8Agrees(given.value, expected.value) ? "right" : "wrong";
      case "exact":
        return Math.abs(given.value - expected.value) <= 1e-9 * expected.margin ||
          Math.abs(given.value - expected.value) <= expected.negligible
          ? "right"
          : "wrong";
      case "unreadable":
        return "unreadable";
      case "decimal": {
        if (Math.abs(given.value - expected.value) <= expected.margin) return "right";
        const rounded = expected.rounded[given.figures - 1];
        if (rounded !== undefined && Number(rounded) === given.value) {
          return given.figures >= key.judging.sig_figs ? "right" : "rounded";
        }
        return "wrong";
      }
      default:
        return "wrong";
    }
  }

  // key.rs `KeyStep::judge`: each value's verdict, and the mistakes that reproduce them.
  function judgeStep(entry, given) {
    let verdicts;
    if (entry.boolean) {
      // A yes or no (`box_hit`): the value is 1 or 0, and so is a mistake's.
      const yes = entry.values.length > 0 && entry.values[0].value === 1;
      verdicts = given.map((g) =>
        g.kind === "unreadable"
          ? "unreadable"
          : (g.kind === "yes" && yes) || (g.kind === "no_hit" && !yes)
            ? "right"
            : "wrong",
      );
      given = given.map((g) =>
        g.kind === "yes" ? { kind: "exact", value: 1 } : g.kind === "no_hit" ? { kind: "exact", value: 0 } : g,
      );
    } else if (entry.values.length === 0) {
      verdicts = given.map((g) =>
        g.kind === "no_hit" ? "right" : g.kind === "unreadable" ? "unreadable" : "wrong",
      );
    } else if (given.length === entry.values.length) {
      verdicts = given.map((g, k) => judgeValue(g, entry.values[k]));
    } else {
      verdicts = entry.values.map(() => "wrong");
    }
    const wrong = verdicts.includes("wrong") && !verdicts.includes("unreadable");
    let mistakes = [];
    if (wrong) {
      // key.rs `KeyMistake::reproduces`: within the margin, or the mistake's value
      // correctly rounded to the figures written, with at least sig_figs of them.
      const reproduces = (m, g, k) => {
        if (g.kind === "rgb8") return rgb8Agrees(g.value, m.values[k]);
        if (g.kind !== "exact" && g.kind !== "decimal") return false;
        if (Math.abs(g.value - m.values[k]) <= m.margins[k]) return true;
        if (g.kind !== "decimal" || g.figures < key.judging.sig_figs) return false;
        const rounded = m.rounded[k][g.figures - 1];
        return rounded !== undefined && Number(rounded) === g.value;
      };
      const found = entry.mistakes.find(
        (m) => given.length === m.values.length && given.every((g, k) => reproduces(m, g, k)),
      );
      if (found) mistakes = found.mistakes;
    }
    return { verdicts: verdicts, mistakes: mistakes };
  }

  function worst(verdicts) {
    return verdicts.reduce((a, b) => (RANK[b] > RANK[a] ? b : a), "right");
  }

  // The text of a step's feedback, as `Report::to_text` writes its line; the expected
  // value only when `showsValue` says so.
  function feedback(field, entry, given, verdicts, verdict) {
    const shown = entry.values.map((v) => v.shown).join(" ; ");
    const value = showsValue(field.step);
    const pending = () =>
      policy.mode === "after"
        ? " " +
          say.exercise_tries
            .split("K").join(String(tries[field.step] || 0))
            .split("N").join(String(policy.tries))
        : "";
    switch (verdict) {
      case "right":
        return say.check_correct;
      case "rounded": {
        const rounded = say.check_rounded_hidden.split("N").join(String(key.judging.sig_figs));
        return value
          ? say.check_rounded.split("N").join(String(key.judging.sig_figs)) + " " + shown
          : rounded + pending();
      }
      case "unreadable": {
        const texts = given.filter((g) => g.kind === "unreadable").map((g) => g.text);
        return (
          say.check_unreadable +
          " « " + texts.join(" », « ") + " »" + say.colon + " " + say.check_unreadable_help
        );
      }
      default: {
        if (entry.boolean) {
          const yes = entry.values.length > 0 && entry.values[0].value === 1;
          return value
            ? say[yes ? "check_box_hit_true" : "check_box_hit_false"]
            : say.check_wrong_plain.replace(/\.$/, "") + "." + pending();
        }
        if (entry.values.length === 0) return say.check_no_hit_expected;
        // "faux ; valeur attendue …", or without the value "faux (…). (essai 1 …)".
        let text = value ? say.check_wrong + " " + shown : say.check_wrong_plain.replace(/\.$/, "");
        const wrong = verdicts
          .map((v, k) => (v !== "right" ? field.components[k] : null))
          .filter((c) => c !== null);
        if (verdicts.length > 1 && wrong.length < verdicts.length) {
          text += " (" + say.check_wrong_components + say.colon + " " + wrong.join(", ") + ")";
        }
        return value ? text : text + "." + pending();
      }
    }
  }

  // carried.rs `agrees`: a typed value is `value` by the rule that accepts a right answer.
  function agrees(g, value) {
    if (g.kind !== "exact" && g.kind !== "decimal") return false;
    if (!Number.isFinite(value)) return false;
    const tolerance = key.judging.tolerance;
    if (Math.abs(g.value - value) <= tolerance * Math.max(Math.abs(value), Number.MIN_VALUE)) {
      return true;
    }
    return (
      g.kind === "decimal" &&
      g.figures >= key.judging.sig_figs &&
      Number(value.toPrecision(g.figures)) === g.value
    );
  }

  // carried.rs `carry_forward`: each wrong step worked correctly from the student's own
  // earlier values — Δ from A, B, C; t from A, B and Δ (else B² − 4AC); the world point
  // from t along the statement's ray; the world normal from the object-space one. Each
  // object apart: a one-object problem's steps, or each scene object's (`objects.N.…`).
  function carryForward(typed) {
    for (const carried of key.carried) carryObject(typed, carried);
    if (key.shade) carryShading(typed, key.shade);
    if (key.objects > 0) carryVisible(typed);
  }

  // carried.rs `carry_visible`: with every object's t typed (a number or "none"), the
  // smallest positive is the student's scene t, and its object their first hit.
  function carryVisible(typed) {
    const names = [];
    let seen = null;
    for (let k = 1; k <= key.objects; k++) {
      const e = typed["objects." + k + ".t"];
      if (!e || e.values.length !== 1) return;
      const g = e.values[0];
      names.push("objects." + k + ".t");
      if (g.kind === "no_hit") continue;
      if (g.kind !== "exact" && g.kind !== "decimal") return;
      if (g.value > 0 && (seen === null || g.value < seen.t)) seen = { k: k, t: g.value };
    }
    const out = [];
    const wrong = (step) => typed[step] && typed[step].verdict === "wrong";
    if (seen && wrong("t") && typed.t.values.length === 1 && agrees(typed.t.values[0], seen.t)) {
      out.push(["t", names]);
    }
    const first = typed.first_hit;
    if (wrong("first_hit") && first.values.length === 1 &&
        (first.values[0].kind === "exact" || first.values[0].kind === "decimal") &&
        first.values[0].value === (seen ? seen.k : 0)) {
      out.push(["first_hit", names]);
    }
    markConsistent(typed, out);
  }

  // Each step found consistent, said under its feedback with the steps it follows from.
  // A consistent step names only the mistakes that also reproduce one of the steps it
  // follows from (carried.rs `upstream_mistakes_only`): the error is further up.
  function markConsistent(typed, out) {
    for (const [step, from] of out) {
      const e = typed[step];
      const line = document.createElement("span");
      line.className = "consistent";
      line.textContent = say.check_consistent.split("STEPS").join(from.join(", "));
      e.out.setAttribute("data-consistent", from.join(" "));
      e.out.appendChild(line);
      const upstream = new Set(from.flatMap((f) => (typed[f] ? typed[f].mistakes : [])));
      const kept = e.mistakes.filter((m) => upstream.has(m));
      if (kept.length === e.mistakes.length) continue;
      for (const hint of e.out.querySelectorAll(".mistake")) hint.remove();
      e.out.removeAttribute("data-mistake");
      showMistakes(e.out, kept, e.shape);
    }
  }

  // The mistakes named under a step's feedback, in order, in the words of its shape.
  function showMistakes(out, mistakes, shape) {
    if (mistakes.length === 0) return;
    out.setAttribute("data-mistake", mistakes.join(" "));
    mistakes.forEach((m, k) => {
      const hint = document.createElement("span");
      hint.className = "mistake";
      hint.textContent =
        (k === 0 ? say.check_likely : say.check_likely_or) +
        say.colon +
        " " +
        (say[m + "_" + shape] || say[m]);
      out.appendChild(hint);
    });
  }

  // shading.rs `carry_shading`: a light's ℓ·n from the student's ℓ and n; its diffuse term
  // from their ℓ·n; the surface's colour from their terms of every light; the colour seen
  // from their surface colour (or their terms) when nothing is reflected or refracted.
  function carryShading(typed, shade) {
    const num = (step) => {
      const e = typed[step];
      if (!e || e.values.length !== 1) return null;
      const g = e.values[0];
      return g.kind === "exact" || g.kind === "decimal" ? g.value : null;
    };
    const vec = (step) => {
      const e = typed[step];
      if (!e || e.values.length !== 3) return null;
      if (!e.values.every((g) => g.kind === "exact" || g.kind === "decimal")) return null;
      return e.values.map((g) => g.value);
    };
    const wrong = (step) => typed[step] && typed[step].verdict === "wrong";
    const agreesVector = (step, expected) => {
      const e = typed[step];
      const scale = Math.max(1, ...expected.map(Math.abs));
      return (
        e.values.length === 3 &&
        [0, 1, 2].every(
          (k) =>
            agrees(e.values[k], expected[k]) ||
            ((e.values[k].kind === "exact" || e.values[k].kind === "decimal") &&
              Math.abs(e.values[k].value - expected[k]) <= key.judging.tolerance * scale),
        )
      );
    };
    const light = (k, part) => "shading.lights." + k + "." + part;
    const out = [];
    const n = vec("shading.normalv");
    shade.lights.forEach((l, k) => {
      const ldn = light(k, "light_dot_normal");
      const lv = vec(light(k, "lightv"));
      if (n && lv && wrong(ldn) && typed[ldn].values.length === 1 &&
          agrees(typed[ldn].values[0], n[0] * lv[0] + n[1] * lv[1] + n[2] * lv[2])) {
        out.push([ldn, ["shading.lights." + k + ".lightv", "shading.normalv"]]);
      }
      const x = num(ldn);
      const diffuse = light(k, "diffuse");
      if (x !== null && wrong(diffuse)) {
        const lit = !l.shadowed && x > 0;
        const expected = l.effective.map((e) => (lit ? e * shade.diffuse * x : 0));
        if (agreesVector(diffuse, expected)) out.push([diffuse, [ldn]]);
      }
    });
    // The sum of every light's ambient, diffuse and specular terms, when all are typed.
    let terms = { steps: [], sum: [0, 0, 0] };
    shade.lights.forEach((_, k) => {
      for (const part of ["ambient", "diffuse", "specular"]) {
        const v = terms && vec(light(k, part));
        if (!v) {
          terms = null;
          return;
        }
        terms.steps.push(light(k, part));
        terms.sum = terms.sum.map((s, c) => s + v[c]);
      }
    });
    if (terms && wrong("shading.surface") && agreesVector("shading.surface", terms.sum)) {
      out.push(["shading.surface", terms.steps]);
    }
    if (shade.colour_is_surface && wrong("shading.colour")) {
      const surface = vec("shading.surface");
      const from = surface ? [surface, ["shading.surface"]] : terms ? [terms.sum, terms.steps] : null;
      if (from && agreesVector("shading.colour", from[0])) out.push(["shading.colour", from[1]]);
    }
    markConsistent(typed, out);
  }

  function carryObject(all, carried) {
    // This object's steps under their own names (`t`, not `objects.2.t`).
    const typed = {};
    for (const name of Object.keys(all)) {
      if (name.startsWith(carried.prefix)) typed[name.slice(carried.prefix.length)] = all[name];
    }
    const num = (step) => {
      const e = typed[step];
      if (!e || e.values.length !== 1) return null;
      const g = e.values[0];
      return g.kind === "exact" || g.kind === "decimal" ? g.value : null;
    };
    const wrong = (step) => typed[step] && typed[step].verdict === "wrong";
    const out = [];
    const [a, b, c, d] = ["a", "b", "c", "discriminant"].map(num);
    if (a !== null && b !== null && c !== null && wrong("discriminant") &&
        agrees(typed.discriminant.values[0], b * b - 4 * a * c)) {
      out.push(["discriminant", ["a", "b", "c"]]);
    }
    if (a !== null && b !== null && a !== 0 && wrong("t")) {
      const [delta, from] =
        d !== null ? [d, ["a", "b", "discriminant"]] : c !== null ? [b * b - 4 * a * c, ["a", "b", "c"]] : [NaN, []];
      if (delta >= 0) {
        const roots = [(-b - Math.sqrt(delta)) / (2 * a), (-b + Math.sqrt(delta)) / (2 * a)].sort((x, y) => x - y);
        const t = roots.find((r) => r > 0);
        if (t !== undefined && agrees(typed.t.values[0], t)) out.push(["t", from]);
      }
    }
    const t = num("t");
    const p = typed.point_world;
    if (t !== null && wrong("point_world") && p.values.length === 3) {
      const [o, v] = carried.ray;
      const point = [0, 1, 2].map((k) => o[k] + v[k] * t);
      const scale = Math.max(1, ...point.map(Math.abs));
      const ok = [0, 1, 2].every(
        (k) =>
          agrees(p.values[k], point[k]) ||
          ((p.values[k].kind === "exact" || p.values[k].kind === "decimal") &&
            Math.abs(p.values[k].value - point[k]) <= key.judging.tolerance * scale),
      );
      if (ok) out.push(["point_world", ["t"]]);
    }
    // The world normal from the student's object-space normal (carried.rs).
    const n = typed.normal_object;
    const w = typed.normal_world;
    const readable = (e) =>
      e && e.values.length === 3 && e.values.every((g) => g.kind === "exact" || g.kind === "decimal");
    if (carried.normal_to_world && wrong("normal_world") && readable(n) && readable(w)) {
      const m = carried.normal_to_world;
      const raw = m.map((row) => row[0] * n.values[0].value + row[1] * n.values[1].value + row[2] * n.values[2].value);
      const length = Math.hypot(...raw);
      if (length > 0) {
        const unit = raw.map((x) => x / length);
        const ok = [0, 1, 2].every(
          (k) => agrees(w.values[k], unit[k]) || Math.abs(w.values[k].value - unit[k]) <= key.judging.tolerance,
        );
        if (ok) out.push(["normal_world", ["normal_object"]]);
      }
    }
    markConsistent(typed, out);
  }

  // The values typed in a field as answer.rs reads them: `empty`, `incomplete` (some
  // boxes left empty) or `ok` with the values.
  function readField(field) {
    let texts = field.inputs.map(
      (name) => document.querySelector('input[name="' + name + '"]').value,
    );
    // The colour seen as CSS writes it, "rgb(67, 34, 13)" (answer.rs `rgb_function`).
    const css =
      field.step === "shading.colour" && texts.slice(1).every((t) => t.trim() === "")
        ? /^rgb\s*\(\s*([0-9]+)[\s,]+([0-9]+)[\s,]+([0-9]+)\s*\)$/i.exec(texts[0].trim())
        : null;
    if (css && [1, 2, 3].every((k) => Number(css[k]) <= 255)) {
      return { status: "ok", filled: 1, values: [1, 2, 3].map((k) => ({ kind: "rgb8", value: Number(css[k]) })) };
    }
    // A vector pasted into its first box, the others empty: its items.
    if (texts.length > 1 && texts.slice(1).every((t) => t.trim() === "")) {
      const parts =
        splitVector(texts[0], texts.length) || (texts.length === 3 ? splitUnitVectors(texts[0]) : null);
      if (parts) texts = parts;
    }
    const filled = texts.filter((t) => t.trim() !== "").length;
    if (filled === 0) return { status: "empty", filled: 0 };
    // The colour seen as "#c32727" in its first box (answer.rs `rgb8_of`).
    const hex =
      field.step === "shading.colour" && filled === 1
        ? /^#?([0-9a-fA-F]{6})$/.exec(texts[0].trim())
        : null;
    // "none" in a vector's first box (a point with no normal): one answer, no value
    // (answer.rs `read_steps`).
    const noneInFirst =
      texts.length > 1 && filled === 1 && readValue(texts[0]).kind === "no_hit";
    if (noneInFirst) texts = [texts[0]];
    if (filled < texts.length && !hex) return { status: "incomplete", filled: filled };
    // The colour seen on 8 bits: "#c32727", or three integers one of which is above 1.
    let values = texts.map(readValue);
    if (field.step === "shading.colour") {
      const ints = texts.map((t) => t.trim()).filter((t) => /^[0-9]+$/.test(t)).map(Number);
      if (hex) {
        values = [0, 2, 4].map((k) => ({ kind: "rgb8", value: parseInt(hex[1].slice(k, k + 2), 16) }));
      } else if (ints.length === 3 && ints.some((i) => i > 1) && ints.every((i) => i <= 255)) {
        values = ints.map((i) => ({ kind: "rgb8", value: i }));
      }
    }
    return { status: "ok", filled: filled, values: values };
  }

  // What a step's name is under: a scene object's or group's `objects.N.`, else nothing.
  function sectionOf(step) {
    const m = /^(objects|groups)\.[0-9]+\./.exec(step);
    return m ? m[0] : "";
  }

  // check/mod.rs `rule_out_contradicted`: a mistake that would have changed an earlier
  // step of the same section the student got right (or rounded right) did not happen.
  function ruledOut(mistake, step, rightSteps) {
    const position = (name) => key.steps.findIndex((s) => s.step === name);
    return rightSteps.some((other) => {
      if (sectionOf(other) !== sectionOf(step) || position(other) >= position(step)) return false;
      const entry = key.steps.find((s) => s.step === other);
      return entry !== undefined && entry.mistakes.some((m) => m.mistakes.includes(mistake));
    });
  }

  // The steps typed right or rounded right, before any is shown.
  function rightOnes() {
    const out = [];
    for (const field of data.fields) {
      const entry = key.steps.find((s) => s.step === field.step);
      const typedField = readField(field);
      if (typedField.status !== "ok") continue;
      const verdict = worst(judgeStep(entry, typedField.values).verdicts);
      if (verdict === "right" || verdict === "rounded") out.push(field.step);
    }
    return out;
  }

  function check() {
    const rightSteps = rightOnes();
    let right = 0;
    let given = 0;
    const typed = {};
    for (const field of data.fields) {
      const entry = key.steps.find((s) => s.step === field.step);
      const out = document.querySelector('[data-feedback-for="' + field.step + '"]');
      const boxes = field.inputs.map((name) => document.querySelector('input[name="' + name + '"]'));
      // A step not right marks its boxes invalid; the verdict is read with them.
      const invalid = (yes) =>
        boxes.forEach((b) => (yes ? b.setAttribute("aria-invalid", "true") : b.removeAttribute("aria-invalid")));
      invalid(false);
      out.replaceChildren();
      out.removeAttribute("data-mistake");
      out.removeAttribute("data-consistent");
      const typedField = readField(field);
      if (typedField.filled > 0) given++;
      if (typedField.status === "empty") {
        out.setAttribute("data-verdict", "empty");
        out.textContent = say.exercise_empty;
        continue;
      }
      if (typedField.status === "incomplete") {
        out.setAttribute("data-verdict", "unreadable");
        out.textContent = say.exercise_incomplete;
        invalid(true);
        continue;
      }
      const values = typedField.values;
      const judged = judgeStep(entry, values);
      judged.mistakes = judged.mistakes.filter((m) => !ruledOut(m, field.step, rightSteps));
      const verdict = worst(judged.verdicts);
      typed[field.step] = {
        values: values,
        verdict: verdict,
        out: out,
        mistakes: judged.mistakes,
        shape: entry.shape,
      };
      if (verdict === "right") right++;
      if (verdict === "wrong" || verdict === "rounded") {
        tries[field.step] = (tries[field.step] || 0) + 1;
      }
      out.setAttribute("data-verdict", verdict);
      invalid(verdict !== "right");
      // How the answer was read, as STACK shows it, before the verdict.
      const read = document.createElement("span");
      read.className = "read";
      read.textContent = say.exercise_read_as + " " + values.map(shownAs).join(" ; ");
      out.appendChild(read);
      // Units after the numbers, read past (check/mod.rs `to_text`).
      const units = [...new Set(values.filter((g) => g.unit).map((g) => g.unit))];
      if (units.length > 0) {
        const note = document.createElement("span");
        note.className = "unit";
        note.textContent = say.check_unit_ignored.split("UNIT").join(units.join(", "));
        out.setAttribute("data-units", units.join(" "));
        out.appendChild(note);
      }
      const line = document.createElement("span");
      line.textContent = feedback(field, entry, values, judged.verdicts, verdict);
      out.appendChild(line);
      showMistakes(out, judged.mistakes, entry.shape);
    }
    carryForward(typed);
    // The wrong steps consistent with the student's own earlier ones, counted apart.
    const consistent = Object.values(typed).filter(
      (e) => e.verdict === "wrong" && e.out.hasAttribute("data-consistent"),
    ).length;
    const summary = document.getElementById("summary");
    summary.textContent = (consistent > 0 ? say.exercise_summary_consistent : say.exercise_summary)
      .split("RIGHT").join(String(right))
      .split("GIVEN").join(String(given))
      .split("COUNT").join(String(data.fields.length))
      .split("CONSISTENT").join(String(consistent));
    const reveal = document.getElementById("show-correction");
    if (reveal) reveal.hidden = false;
  }

  // The check button submits the form (as Enter in a field does): one check a try.
  document.getElementById("answers").addEventListener("submit", (e) => {
    e.preventDefault();
    check();
  });
  const reveal = document.getElementById("show-correction");
  if (reveal) {
    reveal.addEventListener("click", () => {
      const correction = document.getElementById("correction");
      correction.hidden = false;
      reveal.hidden = true;
      // The correction comes into view and takes the keyboard's focus.
      correction.scrollIntoView();
      correction.focus();
      // With the correction open, the feedback may say every expected value.
      correctionOpen = true;
    });
  }
})();
