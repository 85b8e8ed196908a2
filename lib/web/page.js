// The page that `ffl webgl` writes: ffl's WebAssembly module turns the call script into a frame
// (lib/web/ffl_web.cpp: each primitive's GLSL ES 3.00 program, uniforms and vertices), and this
// draws it in WebGL2 as ffl's core-profile drawer draws it in EGL. When the frame is drawn, the
// canvas's PNG goes into <img id="ffl-frame"> and the title becomes "ffl-ready", so that
// `chromium --headless --dump-dom` carries the frame; a failure shows a message on the page and
// titles it "ffl-error: ...". The viewer (`ffl webgl --viewer`) adds controls over the first
// enabled light and the material; each change draws a new frame, with the generated shaders,
// the key, and the per-vertex programs' difference to the CPU reference shown beside it.
'use strict';

const GL_QUADS = 0x0007, GL_QUAD_STRIP = 0x0008, GL_POLYGON = 0x0009, GL_FILL = 0x1B02;

function fail(message) {
  document.getElementById('ffl-message').textContent = message;
  document.title = 'ffl-error: ' + message;
}

function compile(gl, source, type, what) {
  const shader = gl.createShader(type);
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
    throw new Error(what + ' shader did not compile: ' + gl.getShaderInfoLog(shader));
  return shader;
}

// `feedback`: the per-vertex program's front and back colours captured by transform feedback.
function link(gl, program, feedback) {
  const p = gl.createProgram();
  const shaders = [compile(gl, program.vertex, gl.VERTEX_SHADER, 'vertex'), compile(gl, program.fragment, gl.FRAGMENT_SHADER, 'fragment')];
  for (const shader of shaders) gl.attachShader(p, shader);
  if (feedback) gl.transformFeedbackVaryings(p, ['ffl_v_front', 'ffl_v_back'], gl.INTERLEAVED_ATTRIBS);
  gl.linkProgram(p);
  for (const shader of shaders) gl.deleteShader(shader);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error('program did not link: ' + gl.getProgramInfoLog(p));
  return p;
}

function setUniforms(gl, program, uniforms) {
  for (const u of uniforms) {
    const at = gl.getUniformLocation(program, u.name);
    if (at === null) continue;  // removed by the linker, as upload_uniforms skips it natively
    const v = u.values.map((x) => (x === null ? NaN : x));
    switch (u.type) {
      case 'int': gl.uniform1iv(at, new Int32Array(v)); break;
      case 'float': gl.uniform1fv(at, new Float32Array(v)); break;
      case 'vec3': gl.uniform3fv(at, new Float32Array(v)); break;
      case 'vec4': gl.uniform4fv(at, new Float32Array(v)); break;
      case 'mat3': gl.uniformMatrix3fv(at, false, new Float32Array(v)); break;
      case 'mat4': gl.uniformMatrix4fv(at, false, new Float32Array(v)); break;
      default: throw new Error('unknown uniform type ' + u.type);
    }
  }
}

// The per-fragment tests and viewport of a primitive (culling included: one pass draws both
// faces, each program choosing its colours by gl_FrontFacing).
function applyRaster(gl, r, width, height) {
  const set = (cap, on) => (on ? gl.enable(cap) : gl.disable(cap));
  set(gl.DEPTH_TEST, r.depth_test);
  gl.depthFunc(r.depth_func);
  gl.depthMask(r.depth_mask);
  set(gl.SCISSOR_TEST, r.scissor_test);
  gl.scissor(r.scissor[0], r.scissor[1], r.scissor[2], r.scissor[3]);
  if (r.viewport[2] > 0 || r.viewport[3] > 0) gl.viewport(r.viewport[0], r.viewport[1], r.viewport[2], r.viewport[3]);
  else gl.viewport(0, 0, width, height);
  set(gl.CULL_FACE, r.cull_face);
  gl.cullFace(r.cull_face_mode);
  set(gl.POLYGON_OFFSET_FILL, r.offset_fill);
  gl.polygonOffset(r.offset[0], r.offset[1]);
}

// Binds the frame's vertices and materials to the programs' attributes in a new vertex array;
// returns the material attributes' locations (enabled per primitive) and a function that
// deletes what it made (the viewer draws frame after frame).
function bindVertices(gl, frame) {
  const made = [];
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const vertices = gl.createBuffer();
  made.push(vertices);
  gl.bindBuffer(gl.ARRAY_BUFFER, vertices);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(frame.vertices.map((x) => (x === null ? NaN : x))), gl.STATIC_DRAW);
  const stride = 11 * 4;
  gl.vertexAttribPointer(0, 4, gl.FLOAT, false, stride, 0);
  gl.vertexAttribPointer(1, 3, gl.FLOAT, false, stride, 16);
  gl.vertexAttribPointer(2, 4, gl.FLOAT, false, stride, 28);
  for (const a of [0, 1, 2]) gl.enableVertexAttribArray(a);
  const materialLocations = [];
  if (frame.materials.length) {
    const materials = gl.createBuffer();
    made.push(materials);
    gl.bindBuffer(gl.ARRAY_BUFFER, materials);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(frame.materials), gl.STATIC_DRAW);
    const m = 34 * 4;
    for (let k = 0; k < 8; ++k) {
      gl.vertexAttribPointer(3 + k, 4, gl.FLOAT, false, m, 16 * k);
      materialLocations.push(3 + k);
    }
    gl.vertexAttribPointer(11, 2, gl.FLOAT, false, m, 128);
    materialLocations.push(11);
  }
  const release = () => {
    gl.bindVertexArray(null);
    gl.deleteVertexArray(vao);
    for (const b of made) gl.deleteBuffer(b);
  };
  return [materialLocations, release];
}

// Every vertex's front and back colours as the per-vertex programs compute them, read back by
// transform feedback (nothing is rasterised): one "r,g,b,a,back_r,back_g,back_b,back_a" line each.
function readBackVertices(gl, frame) {
  const [materialLocations, release] = bindVertices(gl, frame);
  const programs = frame.programs.map((p) => link(gl, p, true));
  const lines = [];
  gl.enable(gl.RASTERIZER_DISCARD);
  const buffer = gl.createBuffer();
  for (const prim of frame.primitives) {
    if (prim.count === 0) continue;
    gl.useProgram(programs[prim.program]);
    setUniforms(gl, programs[prim.program], prim.uniforms);
    for (const a of materialLocations) prim.vertex_materials ? gl.enableVertexAttribArray(a) : gl.disableVertexAttribArray(a);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, prim.count * 8 * 4, gl.STREAM_READ);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, prim.first, prim.count);
    gl.endTransformFeedback();
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, null);
    const data = new Float32Array(prim.count * 8);
    gl.bindBuffer(gl.COPY_READ_BUFFER, buffer);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, data);
    gl.bindBuffer(gl.COPY_READ_BUFFER, null);
    for (let i = 0; i < prim.count; ++i) lines.push(Array.from(data.subarray(8 * i, 8 * i + 8)).join(','));
  }
  gl.disable(gl.RASTERIZER_DISCARD);
  gl.deleteBuffer(buffer);
  for (const p of programs) gl.deleteProgram(p);
  release();
  const e = gl.getError();
  if (e !== gl.NO_ERROR) throw new Error('WebGL error 0x' + e.toString(16) + ' reading vertices back');
  return lines.join('\n');
}

// Draws the frame; returns what it could not draw as WebGL2 draws it (notes), or throws.
function drawFrame(gl, frame, width, height) {
  const notes = new Set();
  gl.viewport(0, 0, width, height);
  const bg = frame.background || [0, 0, 0, 0];
  gl.clearColor(bg[0], bg[1], bg[2], bg[3]);
  gl.clearDepth(1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);

  const [materialLocations, release] = bindVertices(gl, frame);
  const indices = gl.createBuffer();
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);

  const programs = frame.programs.map((p) => link(gl, p));
  for (const prim of frame.primitives) {
    for (const c of prim.depth_clears) {
      applyRaster(gl, c, width, height);
      gl.clearDepth(c.clear_depth);
      gl.clear(gl.DEPTH_BUFFER_BIT);
    }
    if (prim.count === 0) continue;
    if (prim.raster.polygon_mode[0] !== GL_FILL || prim.raster.polygon_mode[1] !== GL_FILL)
      notes.add('WebGL2 has no polygon modes: polygons in GL_LINE or GL_POINT mode are drawn filled');
    if (prim.mode === 0 && prim.raster.point_size !== 1) notes.add('WebGL2 draws points one pixel wide here: glPointSize is not honoured');
    if (prim.mode >= 1 && prim.mode <= 3 && prim.raster.line_width !== 1) notes.add('WebGL2 draws lines one pixel wide: glLineWidth is not honoured');
    const program = programs[prim.program];
    gl.useProgram(program);
    setUniforms(gl, program, prim.uniforms);
    for (const a of materialLocations) prim.vertex_materials ? gl.enableVertexAttribArray(a) : gl.disableVertexAttribArray(a);
    applyRaster(gl, prim.raster, width, height);
    gl.frontFace(prim.front_face);
    if (prim.mode === GL_QUADS || prim.mode === GL_QUAD_STRIP || prim.mode === GL_POLYGON) {
      if (prim.triangles.length === 0) continue;
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(prim.triangles), gl.STREAM_DRAW);
      gl.drawElements(gl.TRIANGLES, prim.triangles.length, gl.UNSIGNED_INT, 0);
    } else {
      gl.drawArrays(prim.mode, prim.first, prim.count);
    }
    const e = gl.getError();
    if (e !== gl.NO_ERROR) throw new Error('WebGL error 0x' + e.toString(16) + ' drawing a primitive of mode ' + prim.mode);
  }
  gl.finish();
  gl.deleteBuffer(indices);
  for (const p of programs) gl.deleteProgram(p);
  release();
  return [...notes];
}

// The largest difference between the page's per-vertex outputs and the CPU reference's colours.
function largestDifference(lines, reference) {
  let worst = 0;
  lines.split('\n').forEach((line, v) => {
    if (!line) return;
    line.split(',').forEach((x, k) => {
      const a = Number(x), b = reference[8 * v + k];
      if (!(Number.isNaN(a) && (b === null || Number.isNaN(b)))) worst = Math.max(worst, Math.abs(a - (b === null ? NaN : b)) || 0);
    });
  });
  return worst;
}

const text = (id, value) => { document.getElementById(id).textContent = value; };

// One frame: generated by the module under the current options and edits, read back per vertex,
// drawn, and handed to the <img>; the title is "ffl-ready" after each (data-frames counts them).
function render(gl, ffl, script, options, edits) {
  const frame = JSON.parse(ffl.ccall('ffl_web_frame', 'string', ['string', 'string', 'number', 'number', 'number', 'string', 'number'],
                                     [script, options.file, options.frame, options.mode === 'per-fragment' ? 1 : 0, options.uber ? 1 : 0,
                                      edits, options.viewer ? 1 : 0]));
  if (frame.error) throw new Error(frame.error);
  const vertexCount = frame.vertices.length / 11;
  if (vertexCount > options.max_vertices)
    throw new Error(vertexCount + ' vertices is more than this page draws (' + options.max_vertices + ')');
  let vertices = '';
  if (options.mode === 'per-vertex' || options.viewer) {
    // The per-vertex programs' outputs (in per-fragment mode, a second frame's).
    const perVertex = options.mode === 'per-vertex' ? frame : JSON.parse(ffl.ccall('ffl_web_frame', 'string',
        ['string', 'string', 'number', 'number', 'number', 'string', 'number'], [script, options.file, options.frame, 0, options.uber ? 1 : 0, edits, 0]));
    vertices = readBackVertices(gl, perVertex);
    text('ffl-vertices', vertices);
  }
  const notes = drawFrame(gl, frame, options.width, options.height);
  text('ffl-notes', frame.warnings.concat(notes).join('\n'));
  if (options.viewer) {
    const first = frame.primitives.find((p) => p.program !== undefined);
    const program = first ? frame.programs[first.program] : {vertex: '', fragment: '', key: ''};
    text('ffl-key', program.key);
    text('ffl-vertex-shader', program.vertex);
    text('ffl-fragment-shader', program.fragment);
    text('ffl-difference', 'the per-vertex programs against the CPU reference (in the page), ' + vertexCount + ' vertices: largest |difference| ' +
         largestDifference(vertices, frame.reference).toExponential(2));
    window.fflLastFrame = frame;
  }
  document.getElementById('ffl-frame').src = gl.canvas.toDataURL('image/png');
  document.body.dataset.frames = String(Number(document.body.dataset.frames || 0) + 1);
  document.title = 'ffl-ready';
  return frame;
}

// ---- the viewer: controls over the first light the script enables and its front material
function hex(c) {
  return '#' + c.slice(0, 3).map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0')).join('');
}
function rgba(hexColour, alpha) {
  return [1, 3, 5].map((i) => parseInt(hexColour.slice(i, i + 2), 16) / 255).concat([alpha]);
}

function buildViewer(state, redraw) {
  const panel = document.getElementById('ffl-controls');
  const lightIndex = Math.max(0, state.lights.findIndex((l) => l.enabled));
  const light = state.lights[lightIndex];
  const edits = {};
  const add = (label, input) => {
    const row = document.createElement('label');
    row.textContent = label + ' ';
    row.appendChild(input);
    panel.appendChild(row);
    return input;
  };
  const control = (label, id, type, value, onChange, extra = {}) => {
    const input = document.createElement(type === 'select' ? 'select' : 'input');
    if (type !== 'select') input.type = type;
    input.id = id;
    Object.assign(input, extra);
    if (type === 'checkbox') input.checked = value; else input.value = value;
    input.addEventListener(type === 'range' ? 'input' : 'change', () => { onChange(input); redraw(); });
    return add(label, input);
  };
  const mode = control('lighting', 'ffl-mode', 'select', '', (i) => { redraw.options.mode = i.value; });
  for (const m of ['per-vertex', 'per-fragment']) mode.add(new Option(m, m, false, m === redraw.options.mode));
  control('uber', 'ffl-uber', 'checkbox', redraw.options.uber, (i) => { redraw.options.uber = i.checked; });
  const L = 'light' + lightIndex;
  for (const part of ['ambient', 'diffuse', 'specular'])
    control('GL_LIGHT' + lightIndex + ' ' + part, 'ffl-light-' + part, 'color', hex(light[part]),
            (i) => { edits[L + '.' + part] = rgba(i.value, light[part][3]); });
  control('spot cutoff', 'ffl-spot-cutoff', 'range', light.spot_cutoff === 180 ? 90 : light.spot_cutoff,
          (i) => { edits[L + '.spot_cutoff'] = [Number(i.value) >= 90 ? 180 : Number(i.value)]; }, {min: 0, max: 90, step: 1});
  control('spot exponent', 'ffl-spot-exponent', 'range', light.spot_exponent,
          (i) => { edits[L + '.spot_exponent'] = [Number(i.value)]; }, {min: 0, max: 128, step: 1});
  const k = light.attenuation.slice();
  ['constant', 'linear', 'quadratic'].forEach((name, n) =>
    control(name + ' attenuation', 'ffl-attenuation-' + name, 'number', k[n],
            (i) => { k[n] = Math.max(0, Number(i.value) || 0); edits[L + '.attenuation'] = k.slice(); }, {min: 0, step: 0.05}));
  for (const part of ['ambient', 'diffuse', 'specular', 'emission'])
    control('material ' + part, 'ffl-material-' + part, 'color', hex(state.material[part]),
            (i) => { edits['material.' + part] = rgba(i.value, state.material[part][3]); });
  control('shininess', 'ffl-shininess', 'range', state.material.shininess,
          (i) => { edits['material.shininess'] = [Number(i.value)]; }, {min: 0, max: 128, step: 1});
  control('two-sided', 'ffl-two-side', 'checkbox', state.two_side, (i) => { edits.two_side = [i.checked ? 1 : 0]; });
  control('local viewer', 'ffl-local-viewer', 'checkbox', state.local_viewer, (i) => { edits.local_viewer = [i.checked ? 1 : 0]; });

  // Dragging on the canvas turns the light about the eye: azimuth and elevation of its
  // direction (or of its eye-space position, at the same distance).
  const p = light.position, distance = Math.hypot(p[0], p[1], p[2]) || 1;
  let azimuth = Math.atan2(p[0], p[2]), elevation = Math.asin(Math.max(-1, Math.min(1, p[1] / distance))), last = null;
  const canvas = document.getElementById('ffl-canvas');
  canvas.addEventListener('pointerdown', (e) => { last = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener('pointerup', () => { last = null; });
  canvas.addEventListener('pointermove', (e) => {
    if (!last) return;
    azimuth += (e.clientX - last[0]) * 0.02;
    elevation = Math.max(-1.55, Math.min(1.55, elevation - (e.clientY - last[1]) * 0.02));
    last = [e.clientX, e.clientY];
    const d = [Math.cos(elevation) * Math.sin(azimuth), Math.sin(elevation), Math.cos(elevation) * Math.cos(azimuth)];
    edits[L + '.position'] = [d[0] * distance, d[1] * distance, d[2] * distance, p[3]];
    redraw();
  });
  return () => Object.entries(edits).map(([name, v]) => name + '=' + v.join(',')).join(';');
}

// The validation sweep through this browser's compiler (ANGLE's translator, then the driver's):
// every program compiled and linked. Returns "N programs, F failures" and the first failures.
function sweep(gl, ffl) {
  let count = 0;
  const failures = [];
  for (const mode of [0, 1]) {
    for (const program of JSON.parse(ffl.ccall('ffl_web_sweep', 'string', ['number'], [mode]))) {
      ++count;
      try {
        gl.deleteProgram(link(gl, program, false));
      } catch (e) {
        if (failures.length < 5) failures.push((mode ? 'per-fragment' : 'per-vertex') + ' program ' + count + ': ' + e.message);
        else failures.push('');
      }
    }
  }
  return count + ' programs compiled and linked, ' + failures.length + ' failures' + (failures.length ? '\n' + failures.filter(Boolean).join('\n') : '');
}

async function main() {
  const options = JSON.parse(document.getElementById('ffl-options').textContent);
  // The script travels in base64, so that no text in it can end the element early.
  const encoded = atob(document.getElementById('ffl-script').textContent.trim());
  const script = new TextDecoder().decode(Uint8Array.from(encoded, (c) => c.charCodeAt(0)));
  const canvas = document.getElementById('ffl-canvas');
  canvas.width = options.width;
  canvas.height = options.height;
  const gl = canvas.getContext('webgl2', {antialias: false, alpha: true, premultipliedAlpha: false, depth: true,
                                          preserveDrawingBuffer: true});
  if (!gl) return fail('this browser gives no WebGL2 context');
  const debug = gl.getExtension('WEBGL_debug_renderer_info');
  text('ffl-renderer', gl.getParameter(gl.VERSION) + ' | ' + (debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER)));
  const ffl = await createFfl();
  // An apitrace dump's blob files (pointer data), written beside the script in the module's
  // file system, where its parser looks.
  for (const [name, data] of Object.entries(JSON.parse(document.getElementById('ffl-blobs').textContent))) {
    const bytes = Uint8Array.from(atob(data), (c) => c.charCodeAt(0));
    const dir = name.includes('/') ? name.slice(0, name.lastIndexOf('/')) : '';
    if (dir) ffl.FS.mkdirTree(dir);
    ffl.FS.writeFile(name, bytes);
  }
  if (options.sweep) text('ffl-sweep', sweep(gl, ffl));
  const first = render(gl, ffl, script, options, '');
  if (!options.viewer || !first.state) return;
  let edits = () => '';
  const redraw = () => {
    try {
      render(gl, ffl, script, options, edits());
      text('ffl-message', '');
    } catch (e) {
      fail(String(e && e.message ? e.message : e));
    }
  };
  redraw.options = options;
  edits = buildViewer(first.state, redraw);
}
main().catch((e) => fail(String(e && e.message ? e.message : e)));
