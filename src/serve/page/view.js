// holdfast's page, the model view: the colour maps, the 3D mesh (three.js r111) and the 2D
// contour (SVG), each drawing the model, the result's contacts and the user's set.
'use strict';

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

// A bound of the colour scale lo..hi as shown: rounding noise against the scale (-1.4e-17
// beside 0.2) reads 0.
function legendBound(x, lo, hi) {
  return short(Math.abs(x) < 1e-9 * Math.max(Math.abs(lo), Math.abs(hi)) ? 0 : x);
}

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
    legend.innerHTML = `${legendBound(lo, lo, hi)} <span class="ramp" style="background:linear-gradient(90deg,rgb(${a}),rgb(${b}),rgb(${c}))"></span> ${legendBound(hi, lo, hi)} <span title="a few extreme elements would flatten the rest">(2nd to 98th percentile)</span>`;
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
