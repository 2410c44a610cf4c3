"use strict";
// The report's data contract against what the C++ writes and what page.js reads:
//
//   node check_data_contract.js CONTRACT.md PAGE.js CASE.json...
//
// CONTRACT.md (docs/report-data.md) defines each type as a heading "### `Name`" and a table of
// its keys (| key | type | meaning |). From it this writes TypeScript interfaces, then with
// TypeScript's compiler (Debian's node-typescript):
//  - checks each CASE.json, as written by report_data_cases, as a value of ReportData
//    (strictly: no key more, none missing, no null where the type has none), and that every
//    key is written by some case;
//  - type-checks PAGE.js against the interfaces (a key it reads that is not in the contract is
//    an error) and follows each key it reads to its interface, so that every key of the
//    contract must be read somewhere.
// Exits 1 with every problem found, naming the file and line.

const fs = require("fs");
const path = require("path");
const ts = require("typescript");

const problems = [];
const problem = (where, text) => problems.push(`${where}: ${text}`);

// ---- the contract ----

// One type of the tables: "T[]", "T?", "A | B", "[A, B]", a name, a string literal.
function parseType(text, where, names) {
  let at = 0;
  const tokens = text.match(/"[^"]*"|\[\]|[A-Za-z_][A-Za-z0-9_]*|[[\](),|?]/g) || [];
  if (tokens.join("") !== text.replace(/\s+/g, "")) problem(where, `cannot read the type ${text}`);
  const next = () => tokens[at++];
  const expect = (token) => {
    if (tokens[at] !== token) problem(where, `in ${text}: expected ${token} at ${tokens[at]}`);
    at++;
  };
  function primary() {
    const token = next();
    if (token === "(") {
      const inner = union();
      expect(")");
      return `(${inner})`;
    }
    if (token === "[") {
      const items = [union()];
      while (tokens[at] === ",") {
        at++;
        items.push(union());
      }
      expect("]");
      return `[${items.join(", ")}]`;
    }
    if (token && token.startsWith("\"")) return token;
    if (["string", "number", "boolean"].includes(token)) return token;
    if (!names.has(token)) problem(where, `${token} is not a type of the contract`);
    return token;
  }
  function postfix() {
    let type = primary();
    for (;;) {
      if (tokens[at] === "[]") {
        at++;
        type = `${type}[]`;
      } else if (tokens[at] === "?") {
        at++;
        type = `(${type} | null)`;
      } else {
        return type;
      }
    }
  }
  function union() {
    const parts = [postfix()];
    while (tokens[at] === "|") {
      at++;
      parts.push(postfix());
    }
    return parts.length > 1 ? `(${parts.join(" | ")})` : parts[0];
  }
  const type = union();
  if (at !== tokens.length) problem(where, `in ${text}: left over ${tokens.slice(at).join(" ")}`);
  return type;
}

// The table cells of a row, with "\|" inside code spans kept as "|".
function cells(line) {
  return line.trim()
      .replace(/^\||\|$/g, "")
      .split(/(?<!\\)\|/)
      .map((cell) => cell.trim().replace(/\\\|/g, "|"));
}

function readContract(file) {
  const lines = fs.readFileSync(file, "utf8").split("\n");
  const types = [];
  let type = null;
  lines.forEach((line, i) => {
    const where = `${file}:${i + 1}`;
    const heading = line.match(/^#{1,6} `([A-Za-z]+)`\s*$/);
    if (heading) {
      type = {name: heading[1], where, keys: [], header: false};
      types.push(type);
      return;
    }
    if (/^#/.test(line)) type = null;
    if (!type || !line.startsWith("|")) return;
    const row = cells(line);
    if (!type.header) {
      if (row.join(" ") !== "key type meaning") problem(where, "expected | key | type | meaning |");
      type.header = true;
      return;
    }
    if (row.every((cell) => /^-+$/.test(cell))) return;
    const key = row[0].match(/^`([A-Za-z][A-Za-z0-9]*)(\?)?`$/);
    const typeText = row[1] && row[1].match(/^`(.+)`$/);
    if (row.length !== 3 || !key || !typeText || !row[2]) {
      problem(where, "a key's row is | `key` or `key?` | `type` | meaning |");
      return;
    }
    if (type.keys.some((k) => k.name === key[1])) problem(where, `${key[1]} twice in ${type.name}`);
    type.keys.push({name: key[1], optional: !!key[2], typeText: typeText[1], where});
  });
  const names = new Set(types.map((t) => t.name));
  if (names.size !== types.length) problem(file, "a type is defined twice");
  if (!names.has("ReportData")) problem(file, "no type ReportData (the page's data)");
  for (const t of types) {
    if (t.keys.length === 0) problem(t.where, `${t.name} has no keys`);
    for (const key of t.keys) key.type = parseType(key.typeText, key.where, names);
  }
  return types;
}

function declarations(types) {
  return types
      .map(
          (t) => `interface ${t.name} {\n` +
              t.keys.map((key) => `  ${key.name}${key.optional ? "?" : ""}: ${key.type};\n`)
                  .join("") +
              "}\n")
      .join("");
}

// ---- TypeScript over virtual files ----

function program(files, options) {
  const host = ts.createCompilerHost(options);
  const read = host.readFile;
  host.readFile = (name) => (files.has(name) ? files.get(name) : read(name));
  const exists = host.fileExists;
  host.fileExists = (name) => files.has(name) || exists(name);
  const getSourceFile = host.getSourceFile;
  host.getSourceFile = (name, version) => files.has(name) ?
      ts.createSourceFile(name, files.get(name), version, true) :
      getSourceFile(name, version);
  return ts.createProgram([...files.keys()], options, host);
}

function reportDiagnostics(prog, describe) {
  for (const d of ts.getPreEmitDiagnostics(prog)) {
    const text = ts.flattenDiagnosticMessageText(d.messageText, "\n  ");
    if (!d.file) {
      problem("typescript", text);
      continue;
    }
    const {line} = d.file.getLineAndCharacterOfPosition(d.start);
    problem(describe(d.file.fileName, line), text);
  }
}

// The interface and key a property resolves to, if it is one of the contract's.
function contractKey(symbol, contractFile) {
  if (!symbol || !symbol.declarations) return null;
  for (const declaration of symbol.declarations) {
    if (!ts.isPropertySignature(declaration)) continue;
    if (declaration.getSourceFile().fileName !== contractFile) continue;
    const owner = declaration.parent;
    if (ts.isInterfaceDeclaration(owner)) return `${owner.name.text}.${symbol.name}`;
  }
  return null;
}

// The contract's keys that the object types of `type` (a union too) have as `name`.
function keysOfType(checker, type, name, contractFile) {
  const found = [];
  for (const part of type.isUnion() ? type.types : [type]) {
    const key = contractKey(checker.getPropertyOfType(part, name), contractFile);
    if (key) found.push(key);
  }
  return found;
}

// ---- main ----

// What the page finds in the browser that TypeScript 4.8's DOM does not declare.
const pageGlobals = "declare const Plotly: any;\ndeclare const DecompressionStream: any;\n";

function main() {
  const [contractPath, pagePath, ...casePaths] = process.argv.slice(2);
  if (!contractPath || !pagePath || casePaths.length === 0) {
    console.error("usage: check_data_contract.js CONTRACT.md PAGE.js CASE.json...");
    process.exit(2);
  }
  const types = readContract(contractPath);
  const allKeys = new Map();
  for (const t of types) {
    for (const key of t.keys) allKeys.set(`${t.name}.${key.name}`, key);
  }
  const contractFile = "/virtual/report-data.d.ts";
  const contract = declarations(types);

  // What the C++ writes, checked strictly as ReportData.
  const caseFiles = new Map([[contractFile, contract]]);
  const caseNames = new Map();
  casePaths.forEach((casePath, i) => {
    const json = JSON.stringify(JSON.parse(fs.readFileSync(casePath, "utf8")), null, 1);
    const name = `/virtual/case${i}.ts`;
    caseNames.set(name, {path: casePath, lines: json.split("\n")});
    caseFiles.set(name, `const case${i}: ReportData = ${json};\nexport {};\n`);
  });
  const cases =
      program(caseFiles, {strict: true, noEmit: true, lib: ["lib.es2020.d.ts"], types: []});
  reportDiagnostics(cases, (file, line) => {
    const written = caseNames.get(file);
    return written ? `${written.path}, JSON line ${line + 1}: ${written.lines[line].trim()}` :
                     `${contractPath} as TypeScript, line ${line + 1}`;
  });
  const casesChecker = cases.getTypeChecker();
  const written = new Set();
  for (const name of caseNames.keys()) {
    const visit = (node) => {
      if (ts.isObjectLiteralExpression(node)) {
        const type = casesChecker.getContextualType(node);
        if (type) {
          for (const property of node.properties) {
            const key = property.name && property.name.text;
            const keys = keysOfType(casesChecker, type, key, contractFile);
            for (const found of keys) written.add(found);
          }
        }
      }
      ts.forEachChild(node, visit);
    };
    visit(cases.getSourceFile(name));
  }

  // What page.js reads, type-checked against the contract.
  const pageFile = path.resolve(pagePath);
  const pageFiles =
      new Map([[contractFile, contract], ["/virtual/page-globals.d.ts", pageGlobals]]);
  const page = program(new Map([...pageFiles, [pageFile, fs.readFileSync(pageFile, "utf8")]]), {
    allowJs: true,
    checkJs: true,
    noEmit: true,
    target: ts.ScriptTarget.ES2020,
    lib: ["lib.es2020.d.ts", "lib.dom.d.ts", "lib.dom.iterable.d.ts"],
    types: [],
  });
  reportDiagnostics(page, (file, line) => `${file === pageFile ? pagePath : file}:${line + 1}`);
  const pageChecker = page.getTypeChecker();
  const read = new Set();
  const visit = (node) => {
    let keys = [];
    if (ts.isPropertyAccessExpression(node)) {
      // A key of a union (Success | SuitePlanner) is read from each of its types.
      const type = pageChecker.getTypeAtLocation(node.expression);
      keys = type.isUnion() ?
          keysOfType(pageChecker, type, node.name.text, contractFile) :
          [contractKey(pageChecker.getSymbolAtLocation(node.name), contractFile)];
    } else if (ts.isElementAccessExpression(node) && ts.isStringLiteral(node.argumentExpression)) {
      keys = keysOfType(
          pageChecker, pageChecker.getTypeAtLocation(node.expression), node.argumentExpression.text,
          contractFile);
    } else if (ts.isObjectBindingPattern(node)) {
      const type = pageChecker.getTypeAtLocation(node);
      for (const element of node.elements) {
        const name = element.propertyName || element.name;
        if (!ts.isIdentifier(name)) continue;
        keys.push(...keysOfType(pageChecker, type, name.text, contractFile));
      }
    }
    for (const key of keys.filter(Boolean)) read.add(key);
    ts.forEachChild(node, visit);
  };
  visit(page.getSourceFile(pageFile));

  for (const [name, key] of allKeys) {
    if (!written.has(name)) {
      problem(key.where, `${name}: no case writes it (report_data_cases.cpp)`);
    }
    if (!read.has(name)) problem(key.where, `${name}: ${pagePath} does not read it`);
  }
  if (problems.length > 0) {
    console.error(problems.join("\n"));
    console.error(`${problems.length} problems`);
    process.exit(1);
  }
  console.log(
      `${allKeys.size} keys of ${types.length} types: every one written by the ` +
      `${casePaths.length} cases and read by ${pagePath}`);
}

main();
