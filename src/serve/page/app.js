// holdfast's page: a client of the JSON API of `holdfast serve` (README, "Browser").
// Nothing here declares a setting or a default: the form is built from GET /api/solvers, the
// numbers shown come from the server (q1_text is the command line's own formatting).
'use strict';

const state = {
  catalogue: null,        // GET /api/solvers
  groups: [],             // the form's setting groups, in order
  solverGroups: {},       // solver id -> its group
  models: [],
  view: null,             // GET /api/models/NAME
  drawing: null,          // MeshView or ContourView
  result: null,           // the last search result
  job: null,              // the running job's id
  set: [],                // the user's set, in click order
  picked: null,           // the last element clicked
  colourValues: null,
  session: [],            // every finished search of this session
  progressChart: null,
  colouring: 0,           // how many colourings were asked: only the latest answer is drawn
  charts: {},
  runLog: null,
};

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(window.location.search);

// ---------------------------------------------------------------- the API

class ApiError extends Error {
  constructor(status, message) { super(message); this.status = status; }
}

async function api(method, path, body, raw) {
  const options = { method, headers: {} };
  if (body !== undefined) {
    options.body = raw ? body : JSON.stringify(body);
    options.headers['Content-Type'] = raw ? 'application/octet-stream' : 'application/json';
  }
  const response = await fetch(path, options);
  let json = null;
  try { json = await response.json(); } catch (e) { json = null; }
  if (!response.ok) throw new ApiError(response.status, (json && json.error) || `${response.status} ${response.statusText}`);
  return json;
}

function modelPath(name) { return name.split('/').map(encodeURIComponent).join('/'); }

// The status line, or an error in the error line under it (shown in full, wrapped), which stays
// until the next status.
function say(text, isError) {
  $('status').textContent = isError ? '' : text || '';
  const error = $('error');
  error.textContent = isError ? inPageWords(text) : '';
  error.hidden = !isError;
}

// A server message names the command line's flags: a flag the form has as a checkbox is named by
// the checkbox's label instead ("--allow-open false": the "allow-open" checkbox unticked; "give
// --allow-open": tick it), except in a list of flags ("its settings: --prune, --init").
function inPageWords(message) {
  return String(message).replace(/(give )?--([a-z][a-z0-9-]*)(?![a-z0-9-]*[,)])( true| false)?/g, (flag, give, name, value) => {
    const field = state.groups.flatMap((g) => g.fields).find((f) => f.setting.name === name);
    if (!field || field.setting.kind !== 'flag') return flag;
    const box = `the "${name}" checkbox`;
    if (give) return `tick ${box}`;
    return `${box}${value ? (value === ' true' ? ' ticked' : ' unticked') : ''}`;
  });
}

// ---------------------------------------------------------------- numbers as the command line prints them

// printf's %.10g (fmt's {:.10g}), for values the server did not format itself.
// Q2 and Q3 of a result computed with quality q1 are null: absent, not 0.
function formatVolume(x) {
  return x === null ? 'not computed' : formatG10(x);
}

function formatG10(x) {
  if (x === null || x === undefined) return '–';
  if (!isFinite(x)) return String(x);
  if (x === 0) return Object.is(x, -0) ? '-0' : '0';
  const exponential = x.toExponential(9);
  const exponent = parseInt(exponential.split('e')[1], 10);
  if (exponent < -4 || exponent >= 10) {
    let [mantissa, power] = exponential.split('e');
    if (mantissa.includes('.')) mantissa = mantissa.replace(/0+$/, '').replace(/\.$/, '');
    const sign = power[0] === '-' ? '-' : '+';
    const digits = power.replace(/^[+-]/, '').padStart(2, '0');
    return `${mantissa}e${sign}${digits}`;
  }
  let text = x.toFixed(Math.max(0, 9 - exponent));
  if (text.includes('.')) text = text.replace(/0+$/, '').replace(/\.$/, '');
  return text;
}

function short(x) { return x === null || x === undefined ? '–' : Number(x).toPrecision(6).replace(/\.?0+$/, ''); }

// ---------------------------------------------------------------- models

async function loadModels(select) {
  state.models = await api('GET', '/api/models');
  const box = $('model');
  box.innerHTML = '';
  for (const model of state.models) {
    const option = document.createElement('option');
    option.value = model.name;
    option.textContent = `${model.name}  (${model.dimension}D, ${model.element_count})`;
    box.appendChild(option);
  }
  if (select && state.models.some((m) => m.name === select)) box.value = select;
}

async function showModel(name, refine = params.get('refine')) {
  say(`loading ${name}…`);
  const view = await api('GET', `/api/models/${modelPath(name)}${refine ? `?refine=${encodeURIComponent(refine)}` : ''}`);
  state.view = view;
  refreshConditions();  // the model's inapplicable settings hidden
  state.result = null;
  state.set = [];
  state.picked = null;
  state.colourValues = null;
  $('colour').value = 'none';
  if (state.drawing) state.drawing.dispose();
  const container = $('view');
  state.drawing = view.dimension === 3 ? new MeshView(container, view) : new ContourView(container, view);
  $('model-info').textContent = `${view.dimension}D, ${view.element_count} ${view.dimension === 3 ? 'triangles' : 'segments'}, rho ${short(view.rho)}`;
  clearResult();
  setProgress(null);  // the last model's search is not this one's
  if (state.progressChart) {
    state.progressChart.destroy();
    state.progressChart = null;
  }
  showSet();
  say('');
}

function showHover(element) {
  $('hover').textContent = element === null || element === undefined ? '' :
    `element ${element}${state.colourValues && state.colourValues[element] !== undefined ? ` · ${short(state.colourValues[element])}` : ''}`;
}

// ---------------------------------------------------------------- the user's set

function pickElement(element) {
  state.picked = element;
  const at = state.set.indexOf(element);
  if (at >= 0) state.set.splice(at, 1); else state.set.push(element);
  showSet();
  evaluateSet();
  if ($('colour').value === 'distance' || $('colour').value === 'contribution') applyColouring();
  else redraw();
}

function showSet() {
  $('set-elements').textContent = state.set.length ? state.set.join(' ') : 'none';
  if (!state.set.length) for (const id of ['set-q1', 'set-q2', 'set-q3', 'set-force-closure']) $(id).textContent = '–';
  $('set-error').textContent = '';
}

let evaluation = 0;
async function evaluateSet() {
  if (!state.set.length) return;
  const mine = ++evaluation;
  try {
    const result = await api('POST', '/api/evaluate', { model: state.view.name, refine: state.view.refine || undefined, elements: state.set, ...contactSettings() });
    if (mine !== evaluation) return;
    $('set-q1').textContent = result.q1_text || formatG10(result.q1);
    $('set-q2').textContent = formatVolume(result.q2);
    $('set-q3').textContent = formatVolume(result.q3);
    $('set-force-closure').textContent = result.force_closure ? 'yes' : 'no';
    $('set-error').textContent = result.hint || '';
  } catch (error) {
    if (mine === evaluation) $('set-error').textContent = inPageWords(error.message);
  }
}

function redraw() {
  if (!state.drawing) return;
  state.drawing.recolour();
}

// ---------------------------------------------------------------- colourings

async function applyColouring() {
  // Only the latest choice is drawn: an answer that comes after a later choice (a contribution
  // map takes seconds on a large mesh) is dropped, not drawn over it.
  const asked = ++state.colouring, view = state.view;
  const stale = () => asked !== state.colouring || state.view !== view;
  const mode = $('colour').value;
  const name = view.name;
  const refine = state.view.refine ? `&refine=${state.view.refine}` : '';
  const graph = `&neighborhood=${encodeURIComponent(fieldValue('neighborhood', 'extended'))}&distance=${encodeURIComponent(fieldValue('distance', 'euclidean'))}`;
  try {
    if (mode === 'none') {
      state.colourValues = null;
    } else if (mode === 'distance') {
      const from = state.picked !== null ? state.picked : (state.result ? state.result.start_element : null);
      const answer = await api('GET', `/api/distances?model=${encodeURIComponent(name)}&from=${from === null || from === undefined || from < 0 ? 0 : from}${graph}${refine}`);
      if (stale()) return;
      state.colourValues = answer.distances;
      say(`distance from element ${answer.from}`);
    } else if (mode === 'sampling') {
      const start = state.picked !== null ? `&start=${state.picked}` : '';
      const answer = await api('GET', `/api/sampling?model=${encodeURIComponent(name)}${start}${graph}${refine}`);
      if (stale()) return;
      state.colourValues = answer.rank;
      say(`deterministic sampling order from element ${answer.start}`);
    } else if (mode === 'contribution') {
      const elements = state.set.length ? state.set : (state.result ? state.result.elements : []);
      say(`computing each element's contribution to {${elements.join(' ')}}…`);
      const answer = await api('POST', '/api/contribution', { model: name, refine: state.view.refine || undefined, elements, ...contactSettings() });
      if (stale()) return;
      state.colourValues = answer.contribution;
      say(`signed Q1 gained by adding an element to {${answer.elements.join(' ')}} (lost by removing a member)`);
    }
  } catch (error) {
    if (stale()) return;
    state.colourValues = null;
    say(error.message, true);
  }
  redraw();
}

// ---------------------------------------------------------------- searches

function clearResult() {
  for (const id of ['q1', 'elements', 'q2', 'q3', 'force-closure', 'result-status', 'evaluations', 'seconds']) $(id).textContent = '–';
  $('download-json').disabled = $('download-csv').disabled = $('download-picture').disabled = true;
  if (state.drawing) state.drawing.setContacts([], 0);
}

function showResult(result) {
  state.result = result;
  $('q1').textContent = result.q1_text || formatG10(result.q1);
  $('elements').textContent = result.elements_text || (result.elements || []).join(' ');
  $('q2').textContent = formatVolume(result.q2);
  $('q3').textContent = formatVolume(result.q3);
  // null: no set was evaluated (a search cancelled before its first), not "no".
  $('force-closure').textContent = result.force_closure === null || result.force_closure === undefined ? '–' : result.force_closure ? 'yes' : 'no';
  $('result-status').textContent = result.status || '–';
  $('evaluations').textContent = result.evaluations !== undefined ? result.evaluations : '–';
  $('seconds').textContent = result.seconds !== undefined ? short(result.seconds) : '–';
  $('download-json').disabled = $('download-csv').disabled = false;
  $('download-picture').disabled = !(result.contacts && result.contacts.length);  // as the CLI draws no empty set
  state.drawing.setContacts(result.contacts || [], Number(result.mu) || 0);
  redraw();
}

function searchBody() {
  return { model: state.view.name, refine: state.view.refine || undefined, solver: chosenSolver().id, ...changedSettings() };
}

function setProgress(progress) {
  const bar = $('progress-bar');
  if (!progress) { bar.style.width = '0'; bar.classList.remove('indeterminate'); $('progress-text').textContent = ''; return; }
  if (progress.fraction === null || progress.fraction === undefined) bar.classList.add('indeterminate');
  else { bar.classList.remove('indeterminate'); bar.style.width = `${(100 * progress.fraction).toFixed(1)}%`; }
  const best = progress.best === null || progress.best === undefined ? '–' : formatG10(progress.best);
  $('progress-text').textContent = `${progress.line || `${progress.done} of ${progress.total} ${progress.unit}`} · best ${best}`;
}

// A trace as the best value so far against time: a multi-start trace merges its starts, not in
// time order. With the run's seconds, the last best is carried to the run's end.
function bestSoFar(trace, seconds) {
  let best = -Infinity;
  const points = [...trace].sort((a, b) => a.seconds - b.seconds).map((p) => ({ x: p.seconds, y: (best = Math.max(best, p.value)) }));
  if (points.length && seconds > points[points.length - 1].x) points.push({ x: seconds, y: best });
  return points;
}

function progressChart() {
  if (state.progressChart) state.progressChart.destroy();
  state.progressChart = new Chart($('progress-chart'), {
    type: 'scatter',
    data: { datasets: [{ label: 'best', data: [], showLine: true, stepped: true, borderColor: '#2d8a4e', pointRadius: 0, borderWidth: 2 }] },
    options: { animation: false, responsive: true, maintainAspectRatio: false, plugins: { legend: { display: false } },
               scales: { x: { min: 0, ticks: { maxTicksLimit: 4, callback: (value) => `${short(value)} s` } }, y: { ticks: { maxTicksLimit: 3 } } } },
  });
}

// Chart.js widens a flat line's axis by 1 either side, which with three ticks reads -5..5 for a
// Q1 of 0.28: the axis is fitted to the values with a tenth of their size as margin.
function fitValueAxis(chart) {
  const values = chart.data.datasets[0].data.map((p) => p.y);
  if (!values.length) return;
  const low = Math.min(...values);
  const high = Math.max(...values);
  const margin = (high - low) * 0.1 || Math.abs(high) * 0.1 || 1;
  chart.options.scales.y.min = low - margin;
  chart.options.scales.y.max = high + margin;
}

async function runSearch() {
  if (state.job || !state.view) return;
  const body = searchBody();
  $('run').disabled = true;
  $('cancel').disabled = false;
  setProgress(null);
  progressChart();
  say(`searching ${body.model} with ${body.solver}…`);
  updateUrl();
  let id;
  try {
    id = (await api('POST', '/api/search', body)).job;
  } catch (error) {
    say(error.message, true);
    $('run').disabled = false;
    $('cancel').disabled = true;
    return;
  }
  state.job = id;
  const started = Date.now();
  for (;;) {
    let status;
    try {
      status = await api('GET', `/api/jobs/${id}`);
    } catch (error) {
      say(error.message, true);
      break;
    }
    if (status.progress) {
      setProgress(status.progress);
      if (status.progress.best !== null && status.progress.best !== undefined) {
        state.progressChart.data.datasets[0].data.push({ x: status.progress.seconds, y: status.progress.best });
        fitValueAxis(state.progressChart);
        state.progressChart.update();
      }
    }
    if (status.state !== 'running') {
      if (status.state === 'failed') say(status.error, true);
      else {
        const result = status.result;
        if (status.progress) setProgress({ ...status.progress, fraction: status.state === 'done' ? 1 : status.progress.fraction });
        // The polled points miss what happened between polls (all of a run shorter than a poll):
        // the result's trace has every improvement.
        if (result.trace && result.trace.length) {
          state.progressChart.data.datasets[0].data = bestSoFar(result.trace, result.seconds);
          fitValueAxis(state.progressChart);
          state.progressChart.update();
        }
        showResult(result);
        state.session.push({ body, result, state: status.state });
        saveSession();
        renderCompare();
        // The search's own seconds, as the result table gives them (the page's wait adds the polling).
        const seconds = typeof result.seconds === 'number' ? result.seconds : (Date.now() - started) / 1000;
        say(`${status.state}: Q1 ${result.q1_text || formatG10(result.q1)} in ${short(seconds)} s`);
      }
      break;
    }
    await new Promise((resolve) => setTimeout(resolve, 200));
  }
  state.job = null;
  $('run').disabled = false;
  $('cancel').disabled = true;
}

async function cancelSearch() {
  if (!state.job) return;
  say('cancelling: the best set so far is kept…');
  try { await api('DELETE', `/api/jobs/${state.job}`); } catch (error) { say(error.message, true); }
}

// ---------------------------------------------------------------- uploads

async function upload(file) {
  say(`uploading ${file.name}…`);
  try {
    const entry = await api('POST', `/api/models?name=${encodeURIComponent(file.name)}`, file, true);
    await loadModels(entry.name);
    await showModel(entry.name);
    updateUrl();
    say(`${entry.name}: ${entry.element_count} elements`);
  } catch (error) {
    say(error.message, true);
  }
}

// ---------------------------------------------------------------- wiring

function switchTab(name) {
  for (const tab of document.querySelectorAll('.tab')) tab.classList.toggle('active', tab.dataset.tab === name);
  for (const page of document.querySelectorAll('.tab-page')) page.classList.toggle('active', page.id === `tab-${name}`);
  if (name === 'compare') renderCompare();
  if (name === 'runs' && !state.runLog) showRunLog();
}

function wire() {
  for (const tab of document.querySelectorAll('.tab')) tab.addEventListener('click', () => switchTab(tab.dataset.tab));
  $('model').addEventListener('change', async () => { try { await showModel($('model').value); updateUrl(); } catch (e) { say(e.message, true); } });
  $('run').addEventListener('click', runSearch);
  $('cancel').addEventListener('click', cancelSearch);
  $('colour').addEventListener('change', applyColouring);
  for (const id of ['show-cones', 'show-normals']) {
    $(id).addEventListener('change', () => { if (state.result) state.drawing.setContacts(state.result.contacts || [], Number(state.result.mu) || 0); });
  }
  $('set-clear').addEventListener('click', () => { state.set = []; showSet(); redraw(); });
  $('set-from-result').addEventListener('click', () => { if (state.result) { state.set = [...state.result.elements]; showSet(); evaluateSet(); redraw(); } });
  $('download-json').addEventListener('click', () => download(`${baseName()}-result.json`, JSON.stringify(state.result, null, 2) + '\n', 'application/json'));
  $('download-csv').addEventListener('click', () => download(`${baseName()}-contacts.csv`, contactsCsv(state.result, state.view.dimension), 'text/csv'));
  $('download-picture').addEventListener('click', () => downloadPicture());
  for (const id of ['run-log']) $(id).addEventListener('change', showRunLog);
  for (const id of ['run-model', 'run-solver', 'run-mu']) $(id).addEventListener('change', drawRunCharts);
  const drop = $('drop');
  drop.addEventListener('click', () => $('file').click());
  drop.addEventListener('keydown', (e) => { if (e.key === 'Enter') $('file').click(); });
  $('file').addEventListener('change', () => { if ($('file').files[0]) upload($('file').files[0]); });
  drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', (e) => { e.preventDefault(); drop.classList.remove('over'); if (e.dataTransfer.files[0]) upload(e.dataTransfer.files[0]); });
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') { cancelSearch(); return; }
    const typing = ['INPUT', 'SELECT', 'TEXTAREA'].includes(document.activeElement && document.activeElement.tagName);
    if (!typing && !e.ctrlKey && !e.metaKey && !e.altKey && (e.key === 'r' || e.key === 'R')) { e.preventDefault(); runSearch(); }
  });
}

// What a URL holds besides the settings: the view (run on load, the tab shown).
const PAGE_KEYS = ['run', 'tab'];

// The URL's model and settings, checked by the server as a search checks them: the refusal's
// message, or null. The page fills in nothing it refuses (an unknown model, setting or value).
async function urlRefusal(model) {
  const body = { model };
  for (const [key, value] of params.entries()) if (!PAGE_KEYS.includes(key) && key !== 'model') body[key] = value;
  const verdict = await api('POST', '/api/search/check', body);
  return verdict.accepted ? null : verdict.error;
}

async function start() {
  wire();
  loadSession();
  try {
    state.catalogue = await api('GET', '/api/solvers');
    buildForm(state.catalogue);
    const asked = params.get('model');
    await loadModels(asked);
    const first = state.models.find((m) => m.first) || state.models[0];
    if (!first) { say('no models: serve --models DIR', true); return; }
    // A URL that names no model opens the server's first view: the README's main job, not run.
    if (asked === null && first.first_settings) {
      for (const [key, value] of new URLSearchParams(first.first_settings)) params.set(key, value);
    }
    let refusal = await urlRefusal(asked === null ? first.name : asked);
    // Refused too, the form takes what it has fields for, so that mending the one refused value (or
    // ticking allow-open for an open scan) keeps the rest of the URL's settings.
    const unplaced = applyUrlSettings();
    if (refusal === null && unplaced.length) refusal = `the page has no field for ${unplaced.join(', ')} (given in the URL)`;
    // Refused, the URL stays as given, nothing runs, on a model the server has.
    const name = refusal === null || state.models.some((m) => m.name === asked) ? asked || first.name : first.name;
    $('model').value = name;
    await showModel(name, refusal === null ? params.get('refine') : null);
    loadRunLogs().catch((error) => say(error.message, true));
    if (refusal !== null) { say(refusal, true); return; }
    if (params.get('tab')) switchTab(params.get('tab'));
    if (params.get('run') === '1') await runSearch();
  } catch (error) {
    say(error.message, true);
  }
}

document.addEventListener('DOMContentLoaded', start);
