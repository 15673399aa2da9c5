// The CAS editor page: command -> blocks (Blockly), live checks, removed actions, save/open, export.
//
// Every string that comes from the user, the model or the server is put on the page with textContent
// or as a Blockly field value (SVG text), never as HTML. Blocks are derived from GET /api/domain: one
// block type per domain action, one dropdown per entity parameter, a text field per text parameter.
"use strict";

const $ = (id) => document.getElementById(id);
const NONE = "__none__";
const MISSING = "__missing__";  // a required argument the loaded action did not have
const HAT = "cas_program";
const FOREIGN = "cas-foreign";  // an action the domain does not have (no action name has a "-")

const state = {
  domain: null,
  workspace: null,
  programId: null,
  version: null,       // the saved version the open program started from (sent with each save)
  command: "",
  model: "",
  proposed: [],
  removed: [],
  provenance: [],
  mentioned: [],        // entities of the current command (new blocks' arguments default to them)
  edits: [],           // edits since the last save: {kind, actions}
  lastSnapshot: "[]",
  pendingKind: null,    // what the next recorded edit was (set by buttons; else derived from events)
  suppress: 0,          // > 0 while the page itself builds blocks (not a user edit)
  checkRevision: 0,
  checkTimer: null,
  checkInFlight: false,
  checkAgain: false,
};

// ---- helpers -----------------------------------------------------------------------------------

function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") node.className = v;
    else if (k.startsWith("data-")) node.setAttribute(k, v);
    else node[k] = v;
  }
  for (const child of children) node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  return node;
}

function actionText(a) {
  const args = (a.args || []).map((x) => (/^[A-Za-z_][A-Za-z0-9_]*$/.test(x) ? x : JSON.stringify(x)));
  return `${a.name}(${args.join(", ")})`;
}

function showError(message) {
  const box = $("error");
  box.textContent = message;
  box.hidden = !message;
}

async function api(method, url, body) {
  const opts = { method, headers: {} };
  if (body !== undefined) {
    opts.headers["Content-Type"] = "application/json";
    opts.body = JSON.stringify(body);
  }
  let response;
  try {
    response = await fetch(url, opts);
  } catch (err) {
    throw new Error(`cannot reach the server: ${err.message}`);
  }
  const type = response.headers.get("content-type") || "";
  const data = type.includes("application/json") ? await response.json().catch(() => null) : await response.text();
  if (!response.ok) {
    let detail = data && (data.detail || data.message);
    if (Array.isArray(detail)) detail = detail.map((d) => d.msg || JSON.stringify(d)).join("; ");
    const error = new Error(detail ? String(detail) : `${response.status} ${response.statusText}`);
    error.status = response.status;
    throw error;
  }
  return data;
}

// ---- palette: one category and one colour per kind of action -----------------------------------------

// Category colours, in palette order (after Scratch's: each category a distinct, saturated colour that
// its blocks share); the fallback kind ("other") is grey, as App Inventor's built-in "Any" drawers are.
const KIND_COLOURS = ["#4c7fd1", "#d98324", "#8a5cc7", "#c2477a", "#2f9a8a", "#6d8b2e", "#b9524a", "#3c8fb0"];
const OTHER_KIND = "other";
const SEARCH_CATEGORY = "CAS_SEARCH";

function kindColour(kind) {
  if (kind === OTHER_KIND) return "#7b8089";
  const i = state.domain.kinds.indexOf(kind);
  return KIND_COLOURS[(i < 0 ? 0 : i) % KIND_COLOURS.length];
}

function readable(name) {
  return String(name).replace(/_/g, " ");
}

// The toolbox: a "find" category first (the actions that match what is typed in #palette-search), then
// one category per kind, in the domain's order.
function toolbox(domain) {
  const contents = [{ kind: "category", name: "find", colour: "#5b6573", custom: SEARCH_CATEGORY, toolboxitemid: "find" }];
  domain.kinds.forEach((kind) => contents.push({
    kind: "category", name: readable(kind), colour: kindColour(kind), toolboxitemid: `kind-${kind}`,
    contents: domain.actions.filter((a) => a.kind === kind).map((a) => ({ kind: "block", type: `cas_${a.name}` })),
  }));
  return { kind: "categoryToolbox", contents };
}

function matchingActions(query) {
  // Each word typed must begin a word of the action's name, description, kind or keywords.
  const words = query.toLowerCase().split(/\s+/).filter(Boolean);
  if (!words.length) return [];
  return state.domain.actions.filter((a) => {
    const own = [readable(a.name), a.description, readable(a.kind), ...(a.keywords || [])].join(" ").toLowerCase().split(/[^a-z0-9]+/);
    return words.every((w) => own.some((o) => o.startsWith(w)));
  });
}

function searchFlyout() {
  const query = $("palette-search").value.trim();
  const found = matchingActions(query);
  if (!found.length) {
    return [{ kind: "label", text: query ? `no action matches "${query}"` : "type in the box above to find an action" }];
  }
  return found.map((a) => ({ kind: "block", type: `cas_${a.name}` }));
}

function onPaletteSearch() {
  const box = state.workspace.getToolbox();
  const item = box.getToolboxItemById("find");
  if (!$("palette-search").value.trim()) {
    if (box.getSelectedItem() === item) box.clearSelection();
    return;
  }
  if (box.getSelectedItem() === item) box.refreshSelection();
  else box.setSelectedItem(item);
}

// ---- blocks ------------------------------------------------------------------------------------

function defineBlocks(domain) {
  defineEntityField();
  domain.actions.forEach((action) => {
    Blockly.Blocks[`cas_${action.name}`] = {
      init() {
        const input = this.appendDummyInput("MAIN").appendField(readable(action.name));
        action.params.forEach((param, j) => {
          if (j > 0) input.appendField(param.name);
          input.appendField(makeField(param), `A${j}`);
        });
        this.appendDummyInput("STATUS_IN").appendField(new Blockly.FieldLabel(""), "STATUS");
        this.setInputsInline(true);
        this.setPreviousStatement(true, "cas_step");
        this.setNextStatement(true, "cas_step");
        this.setColour(kindColour(action.kind));
        this.setTooltip(`${action.description || action.name} (${readable(action.kind)})`);
      },
    };
  });
  Blockly.Blocks[HAT] = {
    init() {
      this.appendDummyInput().appendField("program");
      this.setNextStatement(true, "cas_step");
      this.setColour(210);
      this.setDeletable(false);
      this.setTooltip("Blocks attached below run in order, top to bottom.");
    },
  };
}

// ---- entity dropdowns: grouped by type, searchable, a sensible default ------------------------------

const SEARCH_FROM = 8;  // a dropdown with more entries than this gets a search box

// The one place a dropdown's entries are built, each [label, value, group]: "(none)" first where the
// parameter may be left out, then each entity that fits, group by group (the server's order), then
// `extra`: values the dropdown does not offer but a block holds (a restored or foreign step, a program
// saved through the API), kept exactly and marked "(invalid)", or "(missing)" for a missing argument.
function entityOptions(param, extra) {
  const out = [];
  if (param.optional || param.candidates.length === 0) out.push(["(none)", NONE, ""]);
  (param.groups || [{ type: "", entities: param.candidates }]).forEach((g) => {
    g.entities.forEach((name) => out.push([readable(name), name, g.type]));
  });
  (extra || []).filter((v) => !param.candidates.includes(v))
    .forEach((v) => out.push([v === MISSING ? "(missing)" : `${readable(v)} (invalid)`, v, "does not fit"]));
  return out;
}

// What a new block's entity argument starts as: an entity the current command mentioned (from the
// first group that holds one, so a room before a thing for "move to"), else the first entity of the
// first group.
function defaultEntity(param) {
  if (param.optional || !param.candidates.length) return NONE;
  const mentioned = new Set(state.mentioned);
  for (const g of param.groups || []) {
    const hit = g.entities.find((name) => mentioned.has(name));
    if (hit) return hit;
  }
  return param.candidates[0];
}

// The entity dropdown: Blockly's, with the menu decorated when it opens. Made once Blockly has loaded
// (defineBlocks), so that a page without Blockly can still say what is missing.
let EntityField = null;

function defineEntityField() {
  EntityField = class extends Blockly.FieldDropdown {
    constructor(param) {
      super(function () {
        const block = this.getSourceBlock && this.getSourceBlock();
        return entityOptions(param, (block && block.casExtra) || []).map(([label, value]) => [label, value]);
      });
      this.param = param;
    }

    showEditor_(e) {
      super.showEditor_(e);
      decorateMenu(this, entityOptions(this.param, (this.getSourceBlock() || {}).casExtra || []));
    }
  };
}

// Group headings above each type's entries and, for a long list, a search box that filters the entries
// as one types (Enter picks the first one left). Blockly's menu stays as it is: its items are only
// hidden or shown, so clicks and the arrow keys work as before.
function decorateMenu(field, options) {
  const content = Blockly.DropDownDiv.getContentDiv();
  const items = Array.from(content.querySelectorAll(".blocklyMenuItem"));
  if (items.length !== options.length) return;  // not the menu this field built
  const headings = [];
  let group = null;
  items.forEach((item, i) => {
    item.dataset.value = options[i][1];
    item.dataset.group = options[i][2];
    if (options[i][2] && options[i][2] !== group) {
      const heading = el("div", { class: "cas-menu-group", role: "presentation" }, readable(options[i][2]));
      heading.dataset.group = options[i][2];
      item.before(heading);
      headings.push(heading);
    }
    group = options[i][2];
  });
  content.style.height = "auto";
  if (options.length <= SEARCH_FROM) return;
  const search = el("input", { type: "search", class: "cas-menu-search", placeholder: `find ${field.param.name}\u2026`,
    "aria-label": `find ${field.param.name}` });
  content.prepend(search);
  search.addEventListener("input", () => {
    const q = search.value.trim().toLowerCase();
    const visibleGroups = new Set();
    items.forEach((item, i) => {
      const hit = !q || options[i][0].toLowerCase().includes(q) || options[i][1].toLowerCase().includes(q)
        || options[i][2].toLowerCase().includes(q);
      item.hidden = !hit;
      if (hit) visibleGroups.add(options[i][2]);
    });
    headings.forEach((h) => { h.hidden = !visibleGroups.has(h.dataset.group); });
  });
  search.addEventListener("keydown", (event) => {
    if (event.key === "Escape") Blockly.DropDownDiv.hideIfOwner(field, true);
    if (event.key === "Enter") {
      event.preventDefault();
      const first = items.find((item) => !item.hidden);
      if (first) {
        field.setValue(first.dataset.value);
        Blockly.DropDownDiv.hideIfOwner(field, true);
      }
    }
    event.stopPropagation();  // typing is for the box, not for the menu's or the workspace's shortcuts
  });
  setTimeout(() => search.focus(), 0);
}

function makeField(param) {
  if (param.text) return new Blockly.FieldTextInput("");
  const field = new EntityField(param);
  field.setValue(defaultEntity(param));
  return field;
}

function actionSchema(name) {
  return state.domain.actions.find((a) => a.name === name);
}

// A value the dropdown does not offer (a restored or foreign step, a program saved through the API)
// is kept exactly: it joins that block's options, marked "(invalid)", and the block says why
// (markForeign). A missing required argument shows as "(missing)" and stays missing.
function setArgs(block, schema, args) {
  block.casExtra = [];
  schema.params.forEach((param, j) => {
    let value = args[j];
    if (value === undefined || value === null) {
      if (param.optional || param.text) return;
      value = MISSING;
    }
    value = String(value);
    const field = block.getField(`A${j}`);
    if (!param.text && !param.candidates.includes(value)) {
      block.casExtra.push(value);
      field.getOptions(false);  // the dropdown caches its options: regenerate them with this value
    }
    field.setValue(value);
  });
}

function blockData(block) {
  try { return JSON.parse(block.data || "{}") || {}; } catch (e) { return {}; }
}

function blockToAction(block) {
  const data = blockData(block);
  if (block.type === FOREIGN) return data.action;
  const name = block.type.slice(4);
  const schema = actionSchema(name);
  const args = [];
  if (!schema) return { name, args };
  for (const [j, param] of schema.params.entries()) {
    const field = block.getField(`A${j}`);
    const value = field ? field.getValue() : "";
    if (value === MISSING) break;  // it had no argument here (nor after)
    if (param.text && value === "" && j >= (data.arity ?? Infinity)) break;
    if (param.optional && (value === NONE || value === "")) continue;
    args.push(value === NONE ? "" : value);
  }
  return { name, args: args.concat(data.surplus || []) };
}

// Why a block holds what the domain does not offer (empty: nothing). Shown as the block's own
// warning, apart from the check's, and kept up to date as its fields change.
function foreignProblems(block) {
  const data = blockData(block);
  if (block.type === FOREIGN) return [`the domain '${state.domain.name}' has no action '${data.action.name}'`];
  const schema = actionSchema(block.type.slice(4));
  if (!schema) return [];
  const problems = [];
  schema.params.forEach((param, j) => {
    const value = block.getField(`A${j}`).getValue();
    if (value === MISSING) problems.push(`its ${param.name} is missing`);
    else if (!param.text && value !== NONE && !param.candidates.includes(value)) {
      problems.push(`'${value}' is not one of the ${param.name}s this domain offers`);
    }
  });
  if ((data.surplus || []).length) {
    problems.push(`${schema.name} takes ${schema.params.length} argument(s); the extra ${data.surplus.map((a) => `'${a}'`).join(", ")} are kept`);
  }
  return problems;
}

function markForeign(block) {
  if (!block || block.type === HAT || !block.rendered) return;
  const problems = foreignProblems(block);
  block.setWarningText(problems.length ? `invalid: ${problems.join("; ")}` : null, "foreign");
}

function hatBlock() {
  return state.workspace.getTopBlocks(false).find((b) => b.type === HAT);
}

function programBlocks() {
  const out = [];
  let block = hatBlock() && hatBlock().getNextBlock();
  while (block) {
    out.push(block);
    block = block.getNextBlock();
  }
  return out;
}

function currentActions() {
  return programBlocks().map(blockToAction);
}

function newBlock(action, from, extra = {}) {
  const schema = actionSchema(action.name);
  const args = (action.args || []).map(String);
  let block;
  if (!schema) {  // never dropped: shown as it is, kept as it is, marked invalid
    block = state.workspace.newBlock(FOREIGN);
    block.getField("TEXT").setValue(actionText({ name: action.name, args }));
    block.data = JSON.stringify({ from: from || [], ...extra, action: { name: action.name, args } });
  } else {
    block = state.workspace.newBlock(`cas_${action.name}`);
    setArgs(block, schema, args);
    const surplus = args.slice(schema.params.length);
    block.data = JSON.stringify({ from: from || [], ...extra, arity: args.length, ...(surplus.length ? { surplus } : {}) });
    if (from && from.length) block.setTooltip(`${schema.description || schema.name}\nfrom the command: ${from.join(", ")}`);
  }
  block.initSvg();
  block.render();
  markForeign(block);
  return block;
}

// The block of an action this domain lacks (another domain's, or one since removed from the file).
function defineForeignBlock() {
  Blockly.Blocks[FOREIGN] = {
    init() {
      this.appendDummyInput("MAIN").appendField("?").appendField(new Blockly.FieldLabel(""), "TEXT");
      this.appendDummyInput("STATUS_IN").appendField(new Blockly.FieldLabel(""), "STATUS");
      this.setInputsInline(true);
      this.setPreviousStatement(true, "cas_step");
      this.setNextStatement(true, "cas_step");
      this.setColour(0);
      this.setTooltip("An action this domain does not have: kept as it is; the check says it is impossible.");
    },
  };
}

function quietly(fn) {
  state.suppress += 1;
  try {
    return fn();
  } finally {
    // Blockly fires events asynchronously; release after they have been delivered.
    setTimeout(() => { state.suppress -= 1; }, 0);
  }
}

// Where each action stands in the model's output: the proposal's i-th action is [i, 1, 0] and the
// k-th removed one [at, 0, k] (before the kept action it preceded). Restore puts an action back
// before the first block that came after it (restoreIndex).
function proposalIndices(actions, proposed) {
  let next = 0;
  return actions.map((a) => {
    const text = JSON.stringify({ name: a.name, args: a.args || [] });
    for (let m = next; m < proposed.length; m++) {
      if (JSON.stringify({ name: proposed[m].name, args: proposed[m].args || [] }) === text) {
        next = m + 1;
        return m;
      }
    }
    return undefined;
  });
}

function compareKeys(a, b) {
  for (let i = 0; i < 3; i++) if (a[i] !== b[i]) return a[i] < b[i] ? -1 : 1;
  return 0;
}

function restoreIndex(key) {
  const blocks = programBlocks();
  const keys = blocks.map((b) => blockData(b).key);
  const after = keys.findIndex((k) => Array.isArray(k) && compareKeys(k, key) > 0);
  if (after >= 0) return after;
  const last = keys.map((k) => Array.isArray(k)).lastIndexOf(true);
  return last >= 0 ? last + 1 : blocks.length;
}

function loadActions(actions, provenance) {
  const places = proposalIndices(actions, state.proposed);
  quietly(() => {
    const ws = state.workspace;
    ws.clear();
    const hat = ws.newBlock(HAT);
    hat.initSvg();
    hat.render();
    hat.moveBy(24, 24);
    let prev = hat;
    actions.forEach((action, i) => {
      const block = newBlock(action, (provenance || [])[i], places[i] === undefined ? {} : { key: [places[i], 1, 0] });
      prev.nextConnection.connect(block.previousConnection);
      prev = block;
    });
  });
  state.workspace.clearUndo();
  state.lastSnapshot = JSON.stringify(actions);
  scheduleCheck(0);
}

function insertBefore(index, actions, kind, extra = {}) {
  const blocks = programBlocks();
  state.pendingKind = kind;
  let prev = index > 0 ? blocks[index - 1] : hatBlock();
  for (const action of actions) {
    const block = newBlock(action, [], extra);
    prev.nextConnection.connect(block.previousConnection);  // the rest of the stack re-attaches below
    prev = block;
  }
}

// ---- edit history and checking --------------------------------------------------------------------

const EDIT_EVENTS = new Set(["create", "delete", "change", "move"]);

function onWorkspaceChange(event) {
  if (event.isUiEvent || state.suppress > 0) return;
  if (!EDIT_EVENTS.has(event.type)) return;
  if (event.type === "change" && event.name === "STATUS") return;
  if (event.type === "change") markForeign(state.workspace.getBlockById(event.blockId));
  scheduleCheck(250);
}

function recordEdit() {
  const actions = currentActions();
  const snapshot = JSON.stringify(actions);
  if (snapshot === state.lastSnapshot) return actions;
  const kind = state.pendingKind || classifyEdit(JSON.parse(state.lastSnapshot || "[]"), actions);
  state.edits.push({ kind, actions });
  state.pendingKind = null;
  state.lastSnapshot = snapshot;
  $("saved-note").textContent = "unsaved changes";
  return actions;
}

// What an edit did, from the programs before and after it (Blockly's events are no guide: a drag
// from the palette fires a create in the flyout and a delete there as well).
function classifyEdit(before, after) {
  if (after.length > before.length) return "add";
  if (after.length < before.length) return "delete";
  const key = (list) => list.map((a) => JSON.stringify(a)).sort().join("\n");
  return key(before) === key(after) ? "move" : "change";
}

function scheduleCheck(delay) {
  clearTimeout(state.checkTimer);
  state.checkTimer = setTimeout(runCheck, delay);
}

// One check in flight at a time: edits made meanwhile are checked together when it returns, so a
// slow check (a planner search) never piles up requests.
async function runCheck() {
  const actions = state.suppress > 0 ? JSON.parse(state.lastSnapshot) : recordEdit();
  if (state.checkInFlight) {
    state.checkAgain = true;
    return;
  }
  const revision = ++state.checkRevision;
  state.checkInFlight = true;
  $("checking").hidden = false;
  try {
    const result = await api("POST", "/api/check", { actions, command: state.command });
    if (!state.checkAgain) showChecks(result, revision);
  } catch (err) {
    showError(`check failed: ${err.message}`);
  } finally {
    state.checkInFlight = false;
    $("checking").hidden = true;
    if (state.checkAgain) {
      state.checkAgain = false;
      scheduleCheck(0);
    }
  }
}

const STATUS_TEXT = { ok: "fine", needs_steps: "needs steps", impossible: "impossible" };
const STATUS_MARK = { ok: "\u2713", needs_steps: "\u26a0", impossible: "\u2717" };
const FLAG_MARK = "\u2691";

// Actions in the words their blocks use (planview.js), whichever notation the server sent.
const words = (a) => (window.casPlanView ? window.casPlanView.words(a) : actionText(a));

function showChecks(result, revision) {
  const list = $("checks");
  list.replaceChildren();
  $("check-engine").textContent = result.engine === "pddl" ? "(PDDL semantics)" : "(admissibility)";
  $("check-note").textContent = result.note || "";
  const summary = result.summary || { status: "", text: "" };
  $("check-summary").textContent = summary.text;
  $("check-summary").dataset.status = summary.status;
  const flags = result.flags || [];
  const flagsOf = (i) => flags.filter((f) => f.index === i);
  const blocks = programBlocks();
  Blockly.Events.disable();
  try {
    result.steps.forEach((step) => {
      const block = blocks[step.index];
      const own = flagsOf(step.index);
      const fine = step.status === "ok" && !own.length;
      let from = [];
      if (block) {
        try { from = JSON.parse(block.data || "{}").from || []; } catch (e) { from = []; }
        block.getField("STATUS").setValue(step.status === "ok" && own.length ? FLAG_MARK : (STATUS_MARK[step.status] || "?"));
        const warning = [step.status === "ok" ? "" : (step.reason || STATUS_TEXT[step.status]), ...own.map((f) => f.text)]
          .filter(Boolean).join("\n");
        block.setWarningText(fine ? null : warning);
      }
      const item = el("li", { "data-status": step.status, "data-index": String(step.index) },
        el("span", { class: "action" }, words(step.action)), " ",
        el("span", { class: "status" }, step.status === "ok" && own.length ? "can happen, but" : (STATUS_TEXT[step.status] || step.status)));
      if (own.length) item.dataset.flagged = "true";
      if (from.length) item.append(el("span", { class: "from" }, `from: ${from.map((w) => `"${w}"`).join(", ")}`));
      if (step.reason) item.append(el("span", { class: "reason" }, step.reason));
      own.forEach((f) => item.append(el("span", { class: "reason flag", "data-kind": f.kind }, f.text)));
      if (step.implied && step.implied.length) {
        item.append(el("span", { class: "implied" }, `implied: ${step.implied.map(words).join(", ")}`));
        const button = el("button", { type: "button", class: "insert-implied" }, "Insert steps");
        button.addEventListener("click", () => insertBefore(step.index, step.implied, "insert_implied"));
        item.append(button);
      }
      list.append(item);
    });
  } finally {
    Blockly.Events.enable();
  }
  const whole = $("check-flags");
  whole.replaceChildren();
  flags.forEach((f) => whole.append(el("li", { "data-kind": f.kind, "data-index": f.index === null ? "" : String(f.index) },
    `${FLAG_MARK} ${f.text}`)));
  if (!result.steps.length) list.append(el("li", { class: "muted" }, "no steps yet: drag actions from the palette"));
  const loose = state.workspace.getAllBlocks(false).filter((b) => b.type !== HAT && b.getRootBlock().type !== HAT).length;
  if (loose) list.append(el("li", { class: "muted loose" }, `${loose} block(s) not attached under "program" are left out`));
  if (window.casPlanView) window.casPlanView.show(result);
  list.dataset.revision = String(revision);
}

// ---- pipeline result, removed actions ------------------------------------------------------------------

function showRemoved(removed) {
  const list = $("removed");
  list.replaceChildren();
  if (!removed.length) list.append(el("li", { class: "muted" }, "none"));
  removed.forEach((r, k) => {
    const item = el("li", {}, el("code", {}, r.text), " ", el("span", { class: "reason" }, r.reason));
    if (r.action) {
      const button = el("button", { type: "button", class: "restore" }, "Restore");
      button.addEventListener("click", () => {
        // back where the model had it, among the proposal's blocks; where that is not known, at the end
        const key = Number.isInteger(r.at) ? [r.at, 0, k] : null;
        insertBefore(key ? restoreIndex(key) : programBlocks().length, [r.action], "restore", key ? { key } : {});
        button.disabled = true;
      });
      item.append(button);
    }
    list.append(item);
  });
}

// A line that says the command names things the domain has no entity for (empty: hidden).
function showUnknown(text) {
  $("unknown").textContent = text;
  $("unknown").hidden = !text;
}

// The entities a command is about: those the pipeline resolved, then the arguments of its proposal.
function mentionedEntities(entities, proposed, sources = {}) {
  const known = new Set(state.domain.entities.map((e) => e.name));
  // Entities the domain only implies (the fridge a soda is in) are not what the command talked about.
  const said = entities.filter((n) => sources[n] !== "implied");
  const names = [...said, ...proposed.flatMap((a) => a.args || [])];
  return [...new Set(names.filter((n) => known.has(n)))];
}

function showProgram(p) {
  state.programId = p.id || null;
  state.version = p.version || null;
  state.command = p.command || "";
  state.model = p.model || "";
  state.proposed = p.proposed || p.actions || [];
  state.removed = p.removed || [];
  state.provenance = p.provenance || [];
  state.mentioned = mentionedEntities(p.entities || [], state.proposed, p.entity_sources || {});
  state.edits = [];
  showConflict(false);
  showUnknown("");
  $("command-shown").textContent = state.command || "(no command yet)";
  $("program-name").value = p.name || state.command;
  $("saved-note").textContent = p.id ? `saved as #${p.id}` : "not saved";
  showRemoved(state.removed);
  const sameAsProposed = JSON.stringify(p.actions) === JSON.stringify(state.proposed);
  loadActions(p.actions || [], sameAsProposed ? state.provenance : []);
}

// Whether there are edits that no save holds; if so the user is asked before they are dropped.
function unsavedEdits() {
  if (state.suppress > 0) return false;
  recordEdit();
  return state.edits.length > 0;
}

function mayDiscard(what) {
  if (!unsavedEdits()) return true;
  return window.confirm(`The program has ${state.edits.length} unsaved edit(s). ${what} discards them. Discard them?`);
}

async function onTranslate(event) {
  event.preventDefault();
  const command = $("command").value;
  if (!mayDiscard("Making new blocks")) return;
  showError("");
  $("busy").hidden = false;
  $("translate").disabled = true;
  document.body.setAttribute("aria-busy", "true");
  try {
    const result = await api("POST", "/api/translate", { command });
    showProgram({ ...result, proposed: result.actions, name: result.command });
    showUnknown(result.unknown_warning || "");
    $("raw").textContent = `entities: ${result.raw.entities || ""}\n\ntranslation:\n${result.raw.translation || ""}`;
  } catch (err) {
    showError(err.message);
  } finally {
    $("busy").hidden = true;
    $("translate").disabled = false;
    document.body.removeAttribute("aria-busy");
  }
}

// ---- saving, opening, export --------------------------------------------------------------------

async function onSave() {
  showError("");
  clearTimeout(state.checkTimer);
  const actions = recordEdit();
  const name = $("program-name").value || state.command || "untitled";
  try {
    let saved;
    if (state.programId) {
      saved = await api("PUT", `/api/programs/${state.programId}`,
        { name, actions, edits: state.edits, version: state.version });
    } else {
      saved = await api("POST", "/api/programs", {
        name, command: state.command || name, proposed: state.proposed, actions, removed: state.removed,
        provenance: state.provenance, model: state.model, edits: state.edits,
      });
    }
    state.programId = saved.id;
    state.version = saved.version;
    state.edits = [];
    showConflict(false);
    $("saved-note").textContent = `saved as #${saved.id}`;
    await refreshPrograms();
  } catch (err) {
    if (err.status === 409) showConflict(true, err.message);
    else showError(`save failed: ${err.message}`);
  }
}

// Another tab or window saved this program since it was opened here: nothing was saved, the blocks
// and their edits stay, and the user chooses (the saved version, or these blocks as a new program).
function showConflict(on, detail = "") {
  $("conflict").hidden = !on;
  $("conflict-detail").textContent = detail;
  if (on) $("saved-note").textContent = "not saved: changed elsewhere";
}

function saveAsNew() {
  state.programId = null;
  state.version = null;
  onSave();
}

async function refreshPrograms() {
  const list = $("programs");
  let programs;
  try {
    programs = await api("GET", "/api/programs");  // the served domain's only
  } catch (err) {
    showError(`cannot list programs: ${err.message}`);
    return;
  }
  list.replaceChildren();
  if (!programs.length) list.append(el("li", { class: "muted" }, "none yet"));
  programs.forEach((p) => {
    const open = el("button", { type: "button", class: "open", "data-id": String(p.id) }, p.name);
    open.addEventListener("click", () => openProgram(p.id));
    const del = el("button", { type: "button", class: "delete", title: "delete" }, "\u00d7");
    del.addEventListener("click", () => deleteProgram(p.id));
    list.append(el("li", { "data-id": String(p.id) }, open, " ",
      el("small", { class: "muted" }, `#${p.id} \u00b7 ${p.steps} steps \u00b7 ${p.domain}`), " ", del));
  });
}

async function openProgram(id, ask = "Opening another program") {
  showError("");
  if (ask && !mayDiscard(ask)) return;
  try {
    const p = await api("GET", `/api/programs/${id}`);
    if (p.domain !== state.domain.name) {  // its actions would not fit these blocks: not opened, nothing lost
      showError(`program #${p.id} belongs to the domain '${p.domain}'; this editor serves '${state.domain.name}'. `
        + `Open it in an editor of its domain (cas serve --domain ${p.domain}); nothing here was changed.`);
      return;
    }
    showProgram(p);
    $("raw").textContent = "";
  } catch (err) {
    showError(err.message);
  }
}

async function deleteProgram(id) {
  try {
    await api("DELETE", `/api/programs/${id}`);
    if (state.programId === id) state.programId = null;
    await refreshPrograms();
  } catch (err) {
    showError(err.message);
  }
}

async function onExport(event) {
  const format = event.currentTarget.dataset.format;
  showError("");
  try {
    const text = await api("POST", "/api/export", {
      format, actions: currentActions(), command: state.command, name: $("program-name").value,
    });
    const body = typeof text === "string" ? text : JSON.stringify(text, null, 2);
    $("export-out").textContent = body;
    const link = $("export-download");
    if (link.href) URL.revokeObjectURL(link.href);
    link.href = URL.createObjectURL(new Blob([body], { type: "text/plain" }));
    link.download = `program.${format}`;
    $("export-box").hidden = false;
    $("export-box").open = true;
  } catch (err) {
    showError(`export failed: ${err.message}`);
  }
}

function onNew() {
  if (!mayDiscard("New")) return;
  showProgram({ actions: [], proposed: [], command: "", name: "" });
  $("raw").textContent = "";
}

// ---- start --------------------------------------------------------------------------------------

async function start() {
  if (typeof Blockly === "undefined") {
    showError("the block library did not load: run bin/setup (npm ci in src/cas/web) and restart cas serve");
    return;
  }
  try {
    state.domain = await api("GET", "/api/domain");
  } catch (err) {
    showError(`cannot load the domain: ${err.message}`);
    return;
  }
  $("domain-name").textContent = `domain: ${state.domain.name} \u00b7 model: ${state.domain.model}`;
  $("programs-domain").textContent = `(${state.domain.name})`;
  defineBlocks(state.domain);
  defineForeignBlock();
  state.workspace = Blockly.inject("workspace", {
    toolbox: toolbox(state.domain),
    media: "/vendor/blockly/media/",
    trashcan: true,
    scrollbars: true,
    sounds: false,
    zoom: { controls: true, startScale: 0.9 },
    move: { scrollbars: true, drag: true, wheel: true },
  });
  state.workspace.registerToolboxCategoryCallback(SEARCH_CATEGORY, searchFlyout);
  state.workspace.addChangeListener(onWorkspaceChange);
  $("palette-search").addEventListener("input", onPaletteSearch);
  onNew();
  $("command-form").addEventListener("submit", onTranslate);
  $("save").addEventListener("click", onSave);
  $("new").addEventListener("click", onNew);
  $("conflict-reload").addEventListener("click", () => openProgram(state.programId, "Reloading the saved version"));
  $("conflict-save-new").addEventListener("click", saveAsNew);
  window.addEventListener("beforeunload", (event) => {
    if (unsavedEdits()) event.preventDefault();  // the browser asks before a reload or close drops them
  });
  document.querySelectorAll("button.export").forEach((b) => b.addEventListener("click", onExport));
  await refreshPrograms();
  const wanted = Number(new URLSearchParams(window.location.search).get("program"));  // ?program=ID opens one
  if (Number.isInteger(wanted) && wanted > 0) await openProgram(wanted, "");
  document.body.dataset.ready = "true";
}

// Read-only hooks for the end-to-end test (block positions, the program as the page reads it).
window.casEditor = {
  get workspace() { return state.workspace; },
  actions: () => currentActions(),
  blockIds: () => programBlocks().map((b) => b.id),
  state: () => ({ programId: state.programId, edits: state.edits.length, command: state.command, version: state.version }),
  problems: () => programBlocks().map(foreignProblems),
};

start();
