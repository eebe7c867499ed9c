// holdfast's page, what is kept and compared: downloads, the URL that holds the view, the
// comparison of this session's results and the run logs of sweeps.
'use strict';

// ---------------------------------------------------------------- downloads

function download(name, text, type) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(new Blob([text], { type }));
  link.download = name;
  document.body.appendChild(link);
  link.click();
  setTimeout(() => { URL.revokeObjectURL(link.href); link.remove(); }, 1000);
}

// The result's contacts with the contact settings it used, as POST /api/picture takes them.
function pictureBody(result) {
  const body = { model: state.view.name, refine: state.view.refine || undefined, contacts: result.contacts,
                 mu: result.mu, 'cone-norm': result.cone_norm, kernel: result.kernel,
                 'force-norm': result.force_norm };
  if (state.view.dimension === 3) body['cone-edges'] = result.cone_edges;
  if (result.lambda_setting === 'explicit') body.lambda = result.lambda;
  if (result.torque_origin_setting === 'explicit') body['torque-origin'] = result.torque_origin.join(',');
  return body;
}

async function downloadPicture() {
  const response = await fetch('/api/picture', { method: 'POST', headers: { 'Content-Type': 'application/json' },
                                                 body: JSON.stringify(pictureBody(state.result)) });
  if (!response.ok) {
    let message = `${response.status} ${response.statusText}`;
    try { message = (await response.json()).error || message; } catch (e) { /* not JSON */ }
    say(message, true);
    return;
  }
  const extension = state.view.dimension === 2 ? 'svg' : 'ply';
  download(`${baseName()}-result.${extension}`, await response.text(), response.headers.get('Content-Type'));
}

function baseName() { return state.view.name.split('/').pop().replace(/\.[^.]+$/, ''); }

function contactsCsv(result, dimension) {
  // The --contacts format: a header naming the columns, every digit, the host element as a comment.
  const lines = [dimension === 2 ? 'x,y,nx,ny' : 'x,y,z,nx,ny,nz'];
  for (const c of result.contacts || []) {
    lines.push(`${[...c.point.slice(0, dimension), ...c.normal.slice(0, dimension)].map((x) => String(x + 0)).join(',')}` +
               (c.element >= 0 ? `  # element ${c.element}` : ''));
  }
  return lines.join('\n') + '\n';
}

// ---------------------------------------------------------------- the URL holds the view

function updateUrl() {
  if (!state.view) return;
  const query = new URLSearchParams();
  query.set('model', state.view.name);
  if (state.view.refine) query.set('refine', state.view.refine);
  query.set('solver', chosenSolver().id);
  for (const [key, value] of Object.entries(changedSettings())) query.set(key, value);
  history.replaceState(null, '', `/?${query.toString()}`);
}

// Fills the form from the URL (checked by the server first: urlRefusal). Returns the settings
// the form has no field for, which the page then refuses too rather than run without them.
function applyUrlSettings() {
  const solver = params.get('solver');
  if (solver && $('solver') && [...$('solver').options].some((option) => option.value === solver)) {
    $('solver').value = solver;
    refreshConditions();
  }
  // Not the page's own keys (PAGE_KEYS), nor those set apart from the fields: model, refine, solver.
  const settings = [...params.entries()].filter(([key]) => ![...PAGE_KEYS, 'model', 'refine', 'solver'].includes(key));
  // Twice: a setting whose condition another one sets appears after the first pass.
  for (let pass = 0; pass < 2; ++pass) {
    for (const [key, value] of settings) {
      const field = findField(key);
      if (field) field.set(value);
    }
    refreshConditions();
  }
  return settings.map(([key]) => key).filter((key) => !findField(key));
}

// ---------------------------------------------------------------- compare

// The session's results survive a reload of the page (a new URL), not the closing of the tab.
function saveSession() {
  try {
    sessionStorage.setItem('holdfast-session', JSON.stringify(state.session.slice(-20)));
  } catch (error) {
    // Full: the oldest results are dropped until the rest fit.
    while (state.session.length > 1) {
      state.session.shift();
      try { sessionStorage.setItem('holdfast-session', JSON.stringify(state.session)); return; } catch (e) { /* smaller */ }
    }
  }
}

function loadSession() {
  try { state.session = JSON.parse(sessionStorage.getItem('holdfast-session') || '[]'); } catch (error) { state.session = []; }
}

function renderCompare() {
  const table = $('compare-table');
  const header = '<tr><th>#</th><th>model</th><th>solver</th><th>m</th><th>mu</th><th>Q1</th><th>Q2</th><th>force closure</th><th>status</th><th>evaluations</th><th>seconds</th><th>elements</th></tr>';
  table.innerHTML = header + state.session.map((entry, i) => {
    const r = entry.result;
    return `<tr><td>${i + 1}</td><td>${escapeHtml(r.model || entry.body.model)}</td><td>${escapeHtml(r.solver || '')}</td><td>${r.points ?? ''}</td>` +
      `<td>${r.mu ?? ''}</td><td>${r.q1_text || formatG10(r.q1)}</td><td>${formatVolume(r.q2)}</td><td>${r.force_closure ? 'yes' : 'no'}</td>` +
      `<td>${escapeHtml(r.status || '')}</td><td>${r.evaluations ?? ''}</td><td>${short(r.seconds)}</td><td class="ids">${escapeHtml(r.elements_text || '')}</td></tr>`;
  }).join('');
  const datasets = state.session.map((entry, i) => ({
    label: `#${i + 1} ${entry.result.model || entry.body.model} ${entry.result.solver} m=${entry.result.points} mu=${entry.result.mu}`,
    data: bestSoFar(entry.result.trace || [], entry.result.seconds),
    showLine: true, stepped: true, pointRadius: 2, borderColor: palette(i), backgroundColor: palette(i),
  }));
  chart('compare', $('compare-chart'), {
    type: 'scatter', data: { datasets },
    options: { animation: false, maintainAspectRatio: false, scales: { x: { type: 'linear', title: { display: true, text: 'seconds' } }, y: { title: { display: true, text: 'quality (trace value)' } } } },
  });
}

function palette(i) {
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22', '#7f7f7f'];
  return colours[i % colours.length];
}

function escapeHtml(text) {
  return String(text).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c]));
}

function chart(key, canvas, config) {
  if (state.charts[key]) state.charts[key].destroy();
  state.charts[key] = new Chart(canvas, config);
  return state.charts[key];
}

// ---------------------------------------------------------------- run logs

async function loadRunLogs() {
  const logs = await api('GET', '/api/runs');
  const select = $('run-log');
  select.innerHTML = logs.length ? '' : '<option value="">(no run logs: serve --runs DIR)</option>';
  for (const log of logs) {
    const option = document.createElement('option');
    option.value = log.name;
    option.textContent = `${log.name} (${log.rows} rows)`;
    select.appendChild(option);
  }
}

function fillFilter(select, values, all) {
  const previous = select.value;
  select.innerHTML = (all ? '<option value="">all</option>' : '') + values.map((v) => `<option>${escapeHtml(v)}</option>`).join('');
  if (values.map(String).includes(previous) || (all && previous === '')) select.value = previous;
}

async function showRunLog() {
  const name = $('run-log').value;
  if (!name) return;
  say(`reading ${name}…`);
  try {
    state.runLog = await api('GET', `/api/runs/${modelPath(name)}`);
  } catch (error) {
    say(error.message, true);
    return;
  }
  const rows = state.runLog.rows.filter((r) => r.status !== 'error');
  const unique = (f) => [...new Set(rows.map(f))].sort((a, b) => (typeof a === 'number' ? a - b : String(a).localeCompare(String(b))));
  fillFilter($('run-model'), unique((r) => r.model), false);
  fillFilter($('run-solver'), unique((r) => r.label || r.solver), true);
  fillFilter($('run-mu'), unique((r) => r.mu), true);
  say('');
  drawRunCharts();
}

// A sweep that stopped before its plan (interrupted, or still running): say so, and how to finish it.
function incompleteNote(experiment, done) {
  if (!experiment || !(experiment.shard_runs > 0)) return '';
  const planned = experiment.shard_runs;
  if (done >= planned && experiment.status !== 'interrupted' && experiment.status !== 'running') return '';
  const how = experiment.status === 'running' ? 'still running' : 'holdfast sweep --resume finishes it';
  return ` (${experiment.status || 'unfinished'}: ${done} of ${planned} planned runs; ${how})`;
}

function mean(values) { return values.reduce((a, b) => a + b, 0) / values.length; }

function drawRunCharts() {
  if (!state.runLog) return;
  const model = $('run-model').value, solver = $('run-solver').value, mu = $('run-mu').value;
  const all = state.runLog.rows.filter((r) => r.status !== 'error' && r.model === model);
  const bySolver = all.filter((r) => !solver || (r.label || r.solver) === solver);
  const byMu = (rows) => rows.filter((r) => mu === '' || String(r.mu) === mu);
  $('run-count').textContent = `${byMu(bySolver).length} runs shown of ${state.runLog.rows.length}` + incompleteNote(state.runLog.experiment, state.runLog.rows.length);
  const ms = [...new Set(all.map((r) => r.points))].sort((a, b) => a - b);
  const mus = [...new Set(all.map((r) => r.mu))].sort((a, b) => a - b);

  // Q1 against m, one line per mu (mean over seeds).
  chart('m', $('chart-m'), {
    type: 'scatter',
    data: { datasets: mus.map((value, i) => ({
      label: `mu ${value}`, showLine: true, borderColor: palette(i), backgroundColor: palette(i),
      data: ms.map((m) => { const rows = bySolver.filter((r) => r.points === m && r.mu === value); return rows.length ? { x: m, y: mean(rows.map((r) => r.q1)) } : null; }).filter(Boolean),
    })) },
    options: { animation: false, maintainAspectRatio: false, scales: { x: { title: { display: true, text: 'm' }, ticks: { stepSize: 1 } }, y: { title: { display: true, text: 'Q1' } } } },
  });

  // Best Q1 over m and mu.
  let best = -Infinity;
  const cell = (m, value) => { const rows = bySolver.filter((r) => r.points === m && r.mu === value); return rows.length ? Math.max(...rows.map((r) => r.q1)) : null; };
  for (const m of ms) for (const value of mus) { const q = cell(m, value); if (q !== null) best = Math.max(best, q); }
  let html = '<table><tr><th>mu \\ m</th>' + ms.map((m) => `<th>${m}</th>`).join('') + '</tr>';
  for (const value of mus) {
    html += `<tr><th>${value}</th>` + ms.map((m) => {
      const q = cell(m, value);
      if (q === null) return '<td></td>';
      const [r, g, b] = ramp(best > 0 ? q / best : 0);
      const light = (r * 0.299 + g * 0.587 + b * 0.114) > 140;
      return `<td style="background:rgb(${r},${g},${b});color:${light ? '#000' : '#fff'}" title="m ${m}, mu ${value}: Q1 ${formatG10(q)}">${q.toPrecision(3)}</td>`;
    }).join('') + '</tr>';
  }
  $('heat').innerHTML = html + '</table>';

  // Solvers against each other and against the best known Q1 of each case (the run log's
  // best_known_q1, which holdfast report's gaps are taken from): means over the runs per m.
  const solvers = [...new Set(all.map((r) => r.label || r.solver))];
  const solverBars = solvers.map((s, i) => ({
    label: s, backgroundColor: palette(i),
    data: ms.map((m) => { const rows = byMu(all).filter((r) => (r.label || r.solver) === s && r.points === m); return rows.length ? mean(rows.map((r) => r.q1)) : null; }),
  }));
  const known = (r) => r.best_known_q1 !== null && r.best_known_q1 !== undefined;
  const bestKnown = { type: 'line', label: 'best known', borderColor: '#222', backgroundColor: '#222', borderDash: [4, 3],
    data: ms.map((m) => { const rows = byMu(all).filter((r) => r.points === m && known(r)); return rows.length ? mean(rows.map((r) => r.best_known_q1)) : null; }) };
  chart('solvers', $('chart-solvers'), {
    type: 'bar',
    data: { labels: ms.map(String), datasets: [...solverBars, bestKnown] },
    options: { animation: false, maintainAspectRatio: false, scales: { x: { title: { display: true, text: 'm' } }, y: { beginAtZero: true, title: { display: true, text: 'mean Q1' } } } },
  });

  // Quality against time: each run's trace (the first 12 runs the filters keep), else its final point.
  const shown = byMu(bySolver).slice(0, 12);
  chart('time', $('chart-time'), {
    type: 'scatter',
    data: { datasets: shown.map((r, i) => {
      const trace = state.runLog.traces[r.run_id] || [];
      const data = trace.length ? bestSoFar(trace, r.seconds) : [{ x: r.seconds, y: r.q1 }];
      return { label: `${r.label || r.solver} m=${r.points} mu=${r.mu} seed ${r.seed}`, data, showLine: true, stepped: true, pointRadius: 1.5, borderColor: palette(i), backgroundColor: palette(i) };
    }) },
    options: { animation: false, maintainAspectRatio: false, plugins: { legend: { display: shown.length <= 8 } },
               scales: { x: { title: { display: true, text: 'seconds' } }, y: { title: { display: true, text: 'quality' } } } },
  });
}
