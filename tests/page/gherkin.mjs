// Parses a Gherkin feature file with Cucumber's own parser (@cucumber/gherkin) and prints,
// as JSON, its scenarios: each one's name, the keyword and text of its steps, and each
// step's data table; a parse error exits 1 with the parser's message.
// Usage: node gherkin.mjs FILE.feature
import { readFileSync } from "node:fs";
import * as Gherkin from "@cucumber/gherkin";
import * as Messages from "@cucumber/messages";

const text = readFileSync(process.argv[2], "utf8");
const parser = new Gherkin.Parser(
  new Gherkin.AstBuilder(Messages.IdGenerator.uuid()),
  new Gherkin.GherkinClassicTokenMatcher(),
);
let doc;
try {
  doc = parser.parse(text);
} catch (e) {
  console.error(String(e.message || e));
  process.exit(1);
}
const scenarios = [];
const visit = (children, rule) => {
  for (const c of children) {
    if (c.rule) visit(c.rule.children, c.rule.name);
    if (c.scenario) {
      scenarios.push({
        rule,
        name: c.scenario.name,
        steps: c.scenario.steps.map((s) => ({
          keyword: s.keyword.trim(),
          text: s.text,
          table: s.dataTable ? s.dataTable.rows.map((r) => r.cells.map((x) => x.value)) : null,
        })),
      });
    }
  }
};
visit(doc.feature.children, null);
console.log(JSON.stringify({ feature: doc.feature.name, scenarios }));
