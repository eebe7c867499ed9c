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

function say(text, isError) {
  const status = $('status');
  status.textContent = text || '';
  status.style.color = isError ? '#ff9c8f' : '#ffd98a';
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
// and no setting whose only_with condition is not met.
function activeFields() {
  const solver = chosenSolver();
  const fields = [];
  for (const group of state.groups) {
    if (group.kind === 'solver' && group.solver.id !== solver.id) continue;
    for (const field of group.fields) {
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

// ---------------------------------------------------------------- colours

function ramp(t) {
  // A perceptually even blue-green-yellow ramp (viridis, five stops).
  const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  t = Math.min(1, Math.max(0, t));
  const x = t * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  return stops[i].map((c, k) => Math.round(c + f * (stops[i + 1][k] - c)));
}

const BASE = [176, 190, 208];
const SET_COLOUR = [240, 140, 30];
const RESULT_COLOUR = [200, 40, 60];

function elementColours(count) {
  const colours = new Array(count);
  const values = state.colourValues;
  // The scale spans the 2nd to the 98th percentile: a few extreme elements do not flatten the rest.
  let lo = Infinity, hi = -Infinity;
  if (values) {
    const finite = values.filter((v) => v !== null && isFinite(v)).sort((a, b) => a - b);
    if (finite.length) {
      lo = finite[Math.floor(0.02 * (finite.length - 1))];
      hi = finite[Math.ceil(0.98 * (finite.length - 1))];
    }
  }
  for (let e = 0; e < count; ++e) {
    if (values && values[e] !== null && isFinite(values[e])) colours[e] = ramp(hi > lo ? (values[e] - lo) / (hi - lo) : 0.5);
    else colours[e] = BASE;
  }
  const resultIds = state.result ? state.result.elements || [] : [];
  if (!values) for (const e of resultIds) if (e < count) colours[e] = RESULT_COLOUR;
  for (const e of state.set) if (e < count) colours[e] = SET_COLOUR;
  const legend = $('legend');
  if (values && isFinite(lo)) {
    const [a, b, c] = [ramp(0), ramp(0.5), ramp(1)];
    legend.innerHTML = `${short(lo)} <span class="ramp" style="background:linear-gradient(90deg,rgb(${a}),rgb(${b}),rgb(${c}))"></span> ${short(hi)}`;
  } else {
    legend.textContent = '';
  }
  return colours;
}

// ---------------------------------------------------------------- the 3D view (three.js r111)

class MeshView {
  constructor(container, view) {
    this.container = container;
    this.view = view;
    this.rho = view.rho;
    const width = container.clientWidth || 600, height = container.clientHeight || 500;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(width, height);
    this.renderer.setClearColor(0xfbfbfc);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    const c = new THREE.Vector3(view.centroid[0], view.centroid[1], view.centroid[2]);
    this.centroid = c;
    this.camera = new THREE.PerspectiveCamera(35, width / height, this.rho * 0.01, this.rho * 100);
    // Upright: the model's longest extent is the view's up (a pawn stands on its base).
    const low = [Infinity, Infinity, Infinity], high = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < view.vertices.length; ++i) {
      low[i % 3] = Math.min(low[i % 3], view.vertices[i]);
      high[i % 3] = Math.max(high[i % 3], view.vertices[i]);
    }
    const extent = high.map((h, k) => h - low[k]);
    const up = extent.indexOf(Math.max(...extent));
    const axes = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
    this.camera.up.copy(axes[up]);
    const side = axes[(up + 1) % 3], front = axes[(up + 2) % 3];
    this.camera.position.copy(c).addScaledVector(front, 3.2 * this.rho).addScaledVector(side, 1.6 * this.rho)
      .addScaledVector(axes[up], 1.2 * this.rho);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    const light = new THREE.DirectionalLight(0xffffff, 0.65);
    light.position.set(1, 2, 3);
    this.camera.add(light);
    this.scene.add(this.camera);
    this.controls = new THREE.OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(c);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());

    // One colour per triangle: the geometry is not indexed, three vertices per face.
    const faces = view.faces, vertices = view.vertices;
    const count = faces.length / 3;
    const positions = new Float32Array(faces.length * 3);
    for (let i = 0; i < faces.length; ++i) {
      const v = faces[i] * 3;
      positions[3 * i] = vertices[v]; positions[3 * i + 1] = vertices[v + 1]; positions[3 * i + 2] = vertices[v + 2];
    }
    this.geometry = new THREE.BufferGeometry();
    this.geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    this.geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(faces.length * 3), 3));
    this.geometry.computeVertexNormals();
    this.mesh = new THREE.Mesh(this.geometry, new THREE.MeshLambertMaterial({ vertexColors: THREE.VertexColors, side: THREE.DoubleSide }));
    this.scene.add(this.mesh);
    this.count = count;
    this.markers = new THREE.Group();
    this.scene.add(this.markers);
    this.raycaster = new THREE.Raycaster();
    this.bindPointer();
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.recolour();
  }

  dispose() {
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.renderer.dispose();
    this.container.innerHTML = '';
  }

  resize() {
    const width = this.container.clientWidth, height = this.container.clientHeight;
    if (!width || !height) return;
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }

  recolour() {
    const colours = elementColours(this.count);
    const attribute = this.geometry.getAttribute('color');
    for (let t = 0; t < this.count; ++t) {
      const [r, g, b] = colours[t];
      for (let k = 0; k < 3; ++k) attribute.setXYZ(3 * t + k, r / 255, g / 255, b / 255);
    }
    attribute.needsUpdate = true;
    this.render();
  }

  elementAt(event) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const mouse = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(mouse, this.camera);
    const hit = this.raycaster.intersectObject(this.mesh)[0];
    return hit ? hit.faceIndex : null;
  }

  bindPointer() {
    const canvas = this.renderer.domElement;
    let down = null, pending = false;
    canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    canvas.addEventListener('pointerup', (e) => {
      // A click, not the end of a drag that orbited the view.
      if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 5) {
        const element = this.elementAt(e);
        if (element !== null) pickElement(element);
      }
      down = null;
    });
    canvas.addEventListener('pointermove', (e) => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(() => {
        pending = false;
        const element = this.elementAt(e);
        showHover(element);
      });
    });
  }

  // The contacts numbered, their inward normals (arrows ending at the surface) and their
  // friction cones (half-angle atan(mu), apex at the contact, outside the part where a
  // fixture would push from), all sized to rho.
  setContacts(contacts, mu) {
    this.markers.children.slice().forEach((child) => this.markers.remove(child));
    const rho = this.rho, length = 0.22 * rho, height = 0.2 * rho;
    const showCones = $('show-cones').checked, showNormals = $('show-normals').checked;
    contacts.forEach((contact, i) => {
      const p = new THREE.Vector3(...contact.point);
      const n = new THREE.Vector3(...contact.normal).normalize();
      const dot = new THREE.Mesh(new THREE.SphereGeometry(0.018 * rho, 16, 12), new THREE.MeshBasicMaterial({ color: 0xc8283c }));
      dot.position.copy(p);
      this.markers.add(dot);
      if (showNormals) {
        const from = p.clone().addScaledVector(n, -length);
        this.markers.add(new THREE.ArrowHelper(n, from, length, 0xc8283c, 0.3 * length, 0.14 * length));
      }
      if (showCones && mu > 0) {
        const cone = new THREE.Mesh(
          new THREE.ConeGeometry(height * mu, height, 32, 1, true),
          new THREE.MeshBasicMaterial({ color: 0x1f77b4, transparent: true, opacity: 0.35, side: THREE.DoubleSide, depthWrite: false }));
        cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), n);
        cone.position.copy(p).addScaledVector(n, -height / 2);
        this.markers.add(cone);
      }
      const label = numberSprite(String(i + 1));
      label.scale.set(0.09 * rho, 0.09 * rho, 1);
      label.position.copy(p).addScaledVector(n, -(Math.max(length, height) + 0.06 * rho));
      this.markers.add(label);
    });
    this.render();
  }
}

function numberSprite(text) {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 64;
  const g = canvas.getContext('2d');
  g.fillStyle = '#c8283c';
  g.beginPath(); g.arc(32, 32, 28, 0, 2 * Math.PI); g.fill();
  g.fillStyle = '#fff';
  g.font = 'bold 34px sans-serif';
  g.textAlign = 'center'; g.textBaseline = 'middle';
  g.fillText(text, 32, 34);
  const material = new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false });
  const sprite = new THREE.Sprite(material);
  sprite.renderOrder = 10;
  return sprite;
}

// ---------------------------------------------------------------- the 2D view (SVG)

const SVG = 'http://www.w3.org/2000/svg';

class ContourView {
  constructor(container, view) {
    this.container = container;
    this.view = view;
    this.rho = view.rho;
    this.count = view.element_count;
    this.contacts = [];
    this.mu = 0;
    this.size = '';
    // Redrawn when the view's size changes (not on every layout pass: the lines stay the same).
    this.resizeObserver = new ResizeObserver(() => {
      const size = `${container.clientWidth}x${container.clientHeight}`;
      if (size !== this.size) this.draw();
    });
    this.resizeObserver.observe(container);
    this.draw();
  }

  dispose() { this.resizeObserver.disconnect(); this.container.innerHTML = ''; }

  draw() {
    const width = this.container.clientWidth || 600, height = this.container.clientHeight || 500;
    this.size = `${this.container.clientWidth}x${this.container.clientHeight}`;
    const v = this.view.vertices, n = v.length / 2;
    let minx = Infinity, miny = Infinity, maxx = -Infinity, maxy = -Infinity;
    for (let i = 0; i < n; ++i) {
      minx = Math.min(minx, v[2 * i]); maxx = Math.max(maxx, v[2 * i]);
      miny = Math.min(miny, v[2 * i + 1]); maxy = Math.max(maxy, v[2 * i + 1]);
    }
    const pad = 0.45 * this.rho;  // room for the cones and the numbers outside the contour
    minx -= pad; miny -= pad; maxx += pad; maxy += pad;
    const s = Math.min(width / (maxx - minx), height / (maxy - miny));
    const ox = (width - s * (maxx - minx)) / 2, oy = (height - s * (maxy - miny)) / 2;
    this.X = (x) => ox + (x - minx) * s;
    this.Y = (y) => oy + (maxy - y) * s;
    const svg = document.createElementNS(SVG, 'svg');
    svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
    const fill = document.createElementNS(SVG, 'polygon');
    fill.setAttribute('points', Array.from({ length: n }, (_, i) => `${this.X(v[2 * i])},${this.Y(v[2 * i + 1])}`).join(' '));
    fill.setAttribute('fill', '#e9edf3');
    svg.appendChild(fill);
    this.segments = [];
    for (let e = 0; e < n; ++e) {
      const a = e, b = (e + 1) % n;
      const line = document.createElementNS(SVG, 'line');
      line.setAttribute('x1', this.X(v[2 * a])); line.setAttribute('y1', this.Y(v[2 * a + 1]));
      line.setAttribute('x2', this.X(v[2 * b])); line.setAttribute('y2', this.Y(v[2 * b + 1]));
      line.setAttribute('stroke-width', n > 200 ? 4 : 6);
      line.setAttribute('stroke-linecap', 'round');
      line.style.cursor = 'pointer';
      line.addEventListener('click', () => pickElement(e));
      line.addEventListener('mouseenter', () => showHover(e));
      line.addEventListener('mouseleave', () => showHover(null));
      svg.appendChild(line);
      this.segments.push(line);
    }
    this.markers = document.createElementNS(SVG, 'g');
    this.markers.setAttribute('pointer-events', 'none');  // clicks reach the segments under the contacts
    svg.appendChild(this.markers);
    this.container.innerHTML = '';
    this.container.appendChild(svg);
    this.svg = svg;
    this.recolour();
    this.setContacts(this.contacts, this.mu);
  }

  recolour() {
    const colours = elementColours(this.count);
    this.segments.forEach((line, e) => line.setAttribute('stroke', `rgb(${colours[e].join(',')})`));
  }

  setContacts(contacts, mu) {
    this.contacts = contacts;
    this.mu = mu;
    if (!this.markers) return;
    this.markers.innerHTML = '';
    const rho = this.rho, length = 0.22 * rho, height = 0.2 * rho;
    const showCones = $('show-cones').checked, showNormals = $('show-normals').checked;
    const add = (tag, attributes) => {
      const node = document.createElementNS(SVG, tag);
      for (const [k, val] of Object.entries(attributes)) node.setAttribute(k, val);
      this.markers.appendChild(node);
      return node;
    };
    contacts.forEach((contact, i) => {
      const [px, py] = contact.point, [nx, ny] = contact.normal;
      const tx = -ny, ty = nx;  // the tangent
      if (showCones && mu > 0) {
        // The 2 cone edges n +- mu t, drawn outside: where the fixture's force comes from.
        const a = [px - height * (nx + mu * tx), py - height * (ny + mu * ty)];
        const b = [px - height * (nx - mu * tx), py - height * (ny - mu * ty)];
        add('polygon', { points: `${this.X(px)},${this.Y(py)} ${this.X(a[0])},${this.Y(a[1])} ${this.X(b[0])},${this.Y(b[1])}`,
                         fill: 'rgba(31,119,180,0.3)', stroke: '#1f77b4', 'stroke-width': 1 });
      }
      if (showNormals) {
        const fx = px - length * nx, fy = py - length * ny;
        add('line', { x1: this.X(fx), y1: this.Y(fy), x2: this.X(px), y2: this.Y(py), stroke: '#c8283c', 'stroke-width': 2 });
        // The head, at the surface.
        const hx = this.X(px), hy = this.Y(py), dx = this.X(px) - this.X(fx), dy = this.Y(py) - this.Y(fy);
        const d = Math.hypot(dx, dy) || 1, ux = dx / d, uy = dy / d, h = 9;
        add('polygon', { points: `${hx},${hy} ${hx - h * ux - 0.5 * h * uy},${hy - h * uy + 0.5 * h * ux} ${hx - h * ux + 0.5 * h * uy},${hy - h * uy - 0.5 * h * ux}`, fill: '#c8283c' });
      }
      add('circle', { cx: this.X(px), cy: this.Y(py), r: 4, fill: '#c8283c' });
      const lx = this.X(px - (Math.max(length, height) + 0.08 * rho) * nx), ly = this.Y(py - (Math.max(length, height) + 0.08 * rho) * ny);
      add('circle', { cx: lx, cy: ly, r: 10, fill: '#c8283c' });
      const text = add('text', { x: lx, y: ly + 4, 'text-anchor': 'middle', fill: '#fff', 'font-size': 12, 'font-weight': 'bold' });
      text.textContent = String(i + 1);
    });
  }
}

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

async function showModel(name) {
  say(`loading ${name}…`);
  const refine = params.get('refine');
  const view = await api('GET', `/api/models/${modelPath(name)}${refine ? `?refine=${encodeURIComponent(refine)}` : ''}`);
  state.view = view;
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
    if (mine === evaluation) $('set-error').textContent = error.message;
  }
}

function redraw() {
  if (!state.drawing) return;
  state.drawing.recolour();
}

// ---------------------------------------------------------------- colourings

async function applyColouring() {
  const mode = $('colour').value;
  const name = state.view.name;
  const refine = state.view.refine ? `&refine=${state.view.refine}` : '';
  const graph = `&neighborhood=${encodeURIComponent(fieldValue('neighborhood', 'extended'))}&distance=${encodeURIComponent(fieldValue('distance', 'euclidean'))}`;
  try {
    if (mode === 'none') {
      state.colourValues = null;
    } else if (mode === 'distance') {
      const from = state.picked !== null ? state.picked : (state.result ? state.result.start_element : null);
      const answer = await api('GET', `/api/distances?model=${encodeURIComponent(name)}&from=${from === null || from === undefined || from < 0 ? 0 : from}${graph}${refine}`);
      state.colourValues = answer.distances;
      say(`distance from element ${answer.from}`);
    } else if (mode === 'sampling') {
      const start = state.picked !== null ? `&start=${state.picked}` : '';
      const answer = await api('GET', `/api/sampling?model=${encodeURIComponent(name)}${start}${graph}${refine}`);
      state.colourValues = answer.rank;
      say(`deterministic sampling order from element ${answer.start}`);
    } else if (mode === 'contribution') {
      const elements = state.set.length ? state.set : (state.result ? state.result.elements : []);
      const answer = await api('POST', '/api/contribution', { model: name, refine: state.view.refine || undefined, elements, ...contactSettings() });
      state.colourValues = answer.contribution;
      say(`signed Q1 gained by adding an element to {${answer.elements.join(' ')}} (lost by removing a member)`);
    }
  } catch (error) {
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
  $('force-closure').textContent = result.force_closure ? 'yes' : 'no';
  $('result-status').textContent = result.status || '–';
  $('evaluations').textContent = result.evaluations !== undefined ? result.evaluations : '–';
  $('seconds').textContent = result.seconds !== undefined ? short(result.seconds) : '–';
  $('download-json').disabled = $('download-csv').disabled = $('download-picture').disabled = false;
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
        say(`${status.state}: Q1 ${result.q1_text || formatG10(result.q1)} in ${short((Date.now() - started) / 1000)} s`);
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

function applyUrlSettings() {
  if (params.get('solver') && $('solver')) { $('solver').value = params.get('solver'); refreshConditions(); }
  // Twice: a setting whose condition another one sets appears after the first pass.
  for (let pass = 0; pass < 2; ++pass) {
    for (const [key, value] of params.entries()) {
      if (['model', 'run', 'refine', 'solver', 'tab'].includes(key)) continue;
      const field = findField(key);
      if (field) field.set(value);
    }
    refreshConditions();
  }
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
    label: `#${i + 1} ${entry.result.solver} m=${entry.result.points} mu=${entry.result.mu}`,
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

function mean(values) { return values.reduce((a, b) => a + b, 0) / values.length; }

function drawRunCharts() {
  if (!state.runLog) return;
  const model = $('run-model').value, solver = $('run-solver').value, mu = $('run-mu').value;
  const all = state.runLog.rows.filter((r) => r.status !== 'error' && r.model === model);
  const bySolver = all.filter((r) => !solver || (r.label || r.solver) === solver);
  const byMu = (rows) => rows.filter((r) => mu === '' || String(r.mu) === mu);
  $('run-count').textContent = `${byMu(bySolver).length} runs shown of ${state.runLog.rows.length}`;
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
    options: { animation: false, maintainAspectRatio: false, scales: { x: { title: { display: true, text: 'm' } }, y: { title: { display: true, text: 'mean Q1' } } } },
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

async function start() {
  wire();
  loadSession();
  try {
    state.catalogue = await api('GET', '/api/solvers');
    buildForm(state.catalogue);
    applyUrlSettings();
    await loadModels(params.get('model'));
    const name = params.get('model') && state.models.some((m) => m.name === params.get('model')) ? params.get('model')
               : state.models.length ? (state.models.find((m) => m.first) || state.models[0]).name : null;
    if (!name) { say('no models: serve --models DIR', true); return; }
    // A URL that names no model opens the server's first view: the README's main job, not run.
    const first = state.models.find((m) => m.name === name && m.first_settings);
    if (!params.get('model') && first) {
      for (const [key, value] of new URLSearchParams(first.first_settings)) params.set(key, value);
      applyUrlSettings();
    }
    $('model').value = name;
    await showModel(name);
    loadRunLogs().catch((error) => say(error.message, true));
    if (params.get('tab')) switchTab(params.get('tab'));
    if (params.get('run') === '1') await runSearch();
  } catch (error) {
    say(error.message, true);
  }
}

document.addEventListener('DOMContentLoaded', start);
