// holdfast's page, the form: the case, limit and solver settings built from GET /api/solvers
// (nothing here declares a setting or a default). Loaded after app.js, whose state it fills.
'use strict';

// ---------------------------------------------------------------- the form, from the declarations

function isSettingList(value) {
  return Array.isArray(value) && value.length > 0 && value.every((s) => s && typeof s === 'object' && 'name' in s && 'kind' in s);
}

function defaultText(setting) {
  const value = setting.default;
  if (value === null || value === undefined) return '';
  // A default outside the allowed range (points: 0, at least 1) means the setting must be given.
  if (typeof value === 'number' && setting.minimum !== undefined && value < setting.minimum) return '';
  if (typeof value === 'boolean') return value ? 'true' : 'false';
  return String(value);
}

function title(key) { return key.replace(/_/g, ' '); }

// One field: its row, its current text, whether it differs from the default.
function makeField(setting) {
  const row = document.createElement('div');
  row.className = 'setting';
  row.title = setting.help || '';
  const label = document.createElement('label');
  label.textContent = setting.name;
  const id = `field-${Math.random().toString(36).slice(2)}`;
  label.htmlFor = id;
  let input;
  if (setting.kind === 'choice') {
    input = document.createElement('select');
    for (const choice of setting.choices || []) {
      const option = document.createElement('option');
      option.value = option.textContent = choice;
      input.appendChild(option);
    }
    input.value = defaultText(setting);
  } else if (setting.kind === 'flag') {
    input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = setting.default === true;
  } else {
    input = document.createElement('input');
    input.type = 'text';
    if (setting.kind === 'integer' || setting.kind === 'number') input.inputMode = 'decimal';
    input.value = defaultText(setting);
    const bounds = [];
    if (setting.minimum !== undefined) bounds.push(`>= ${setting.minimum}`);
    if (setting.maximum !== undefined) bounds.push(`<= ${setting.maximum}`);
    input.placeholder = defaultText(setting) || (bounds.join(', ') || setting.kind);
  }
  input.id = id;
  input.dataset.setting = setting.name;
  row.append(label, input);
  const field = {
    setting, row, input,
    text() { return setting.kind === 'flag' ? (input.checked ? 'true' : 'false') : input.value.trim(); },
    set(text) {
      if (setting.kind === 'flag') input.checked = text === 'true' || text === '1' || text === '';
      else input.value = text;
      field.mark();
    },
    changed() { return field.text() !== defaultText(setting) && !(setting.kind !== 'flag' && field.text() === ''); },
    mark() { row.classList.toggle('changed', field.changed()); },
  };
  input.addEventListener('input', () => { field.mark(); refreshConditions(); });
  input.addEventListener('change', () => { field.mark(); refreshConditions(); });
  return field;
}

function makeGroup(key, settings, open) {
  const details = document.createElement('details');
  details.open = open;
  const summary = document.createElement('summary');
  summary.textContent = title(key);
  details.appendChild(summary);
  const group = { key, details, fields: settings.map(makeField) };
  for (const field of group.fields) details.appendChild(field.row);
  return group;
}

// Groups of the catalogue besides the solvers and the run: the case's declarations and the
// limits, under whatever keys the library gives them.
function declaredGroups(catalogue) {
  const found = [];
  for (const [key, value] of Object.entries(catalogue)) {
    if (key === 'solvers' || key === 'run_settings') continue;
    if (isSettingList(value)) found.push([key, value]);
    else if (value && typeof value === 'object' && !Array.isArray(value)) {
      for (const [inner, list] of Object.entries(value)) if (isSettingList(list)) found.push([`${key} ${inner}`, list]);
    }
  }
  return found;
}

function buildForm(catalogue) {
  const box = $('settings');
  box.innerHTML = '';
  state.groups = [];
  const declared = declaredGroups(catalogue);
  const isLimits = ([key]) => /limit/i.test(key);
  for (const entry of declared.filter((e) => !isLimits(e))) {
    const group = makeGroup(entry[0], entry[1], true);
    group.kind = 'case';
    state.groups.push(group);
    box.appendChild(group.details);
  }
  // The solver, then its own settings (one group per solver, the chosen one shown).
  const solverRow = document.createElement('div');
  solverRow.className = 'setting';
  solverRow.innerHTML = '<label for="solver">solver</label>';
  const select = document.createElement('select');
  select.id = 'solver';
  for (const solver of catalogue.solvers) {
    const option = document.createElement('option');
    option.value = option.textContent = solver.id;
    option.title = solver.summary;
    select.appendChild(option);
  }
  solverRow.appendChild(select);
  box.appendChild(solverRow);
  const summary = document.createElement('div');
  summary.id = 'solver-summary';
  summary.className = 'small';
  box.appendChild(summary);
  state.solverGroups = {};
  for (const solver of catalogue.solvers) {
    const group = makeGroup(`${solver.id} settings`, solver.settings || [], true);
    group.kind = 'solver';
    group.solver = solver;
    state.solverGroups[solver.id] = group;
    state.groups.push(group);
    box.appendChild(group.details);
  }
  if (isSettingList(catalogue.run_settings)) {
    const group = makeGroup('run settings', catalogue.run_settings, false);
    group.kind = 'run';
    state.groups.push(group);
    box.appendChild(group.details);
  }
  for (const entry of declared.filter(isLimits)) {
    const group = makeGroup(entry[0], entry[1], true);
    group.kind = 'limits';
    state.groups.push(group);
    box.appendChild(group.details);
  }
  select.addEventListener('change', refreshConditions);
  refreshConditions();
}

function chosenSolver() {
  const id = $('solver') ? $('solver').value : null;
  return state.catalogue.solvers.find((s) => s.id === id) || state.catalogue.solvers[0];
}

// The groups and fields that apply now: the chosen solver's settings, the limits it honours,
// no setting whose only_with condition is not met, and none the model refuses (cone-edges in 2D).
function activeFields() {
  const solver = chosenSolver();
  const inapplicable = new Set((state.view && state.view.inapplicable_settings) || []);
  const fields = [];
  for (const group of state.groups) {
    if (group.kind === 'solver' && group.solver.id !== solver.id) continue;
    for (const field of group.fields) {
      if (group.kind === 'case' && inapplicable.has(field.setting.name)) continue;
      if (group.kind === 'limits' && solver.limits && !solver.limits.includes(field.setting.name)) continue;
      const condition = field.setting.only_with;
      if (condition) {
        const other = group.fields.find((f) => f.setting.name === condition.setting);
        if (other && !condition.values.includes(other.text())) continue;
      }
      fields.push(field);
    }
  }
  return fields;
}

function refreshConditions() {
  if (!state.catalogue) return;
  const solver = chosenSolver();
  $('solver-summary').textContent = solver.summary || '';
  const active = new Set(activeFields());
  for (const group of state.groups) {
    const shown = group.kind !== 'solver' || group.solver.id === solver.id;
    let any = false;
    for (const field of group.fields) {
      field.row.style.display = active.has(field) ? '' : 'none';
      any = any || active.has(field);
    }
    group.details.style.display = shown && any ? '' : 'none';
  }
}

function findField(name) {
  const wanted = name.replace(/_/g, '-');
  return activeFields().find((f) => f.setting.name === wanted);
}

// The settings that differ from their defaults, keyed by flag name.
function changedSettings(filter) {
  const body = {};
  for (const field of activeFields()) {
    if (filter && !filter(field)) continue;
    if (field.changed()) body[field.setting.name] = field.text();
  }
  return body;
}

function contactSettings() {
  const names = new Set(state.catalogue.evaluate_settings || []);
  return changedSettings((field) => names.has(field.setting.name));
}

function fieldValue(name, fallback) {
  const field = findField(name);
  return field ? field.text() : fallback;
}
