// The page that `ffl webgl` writes: ffl's WebAssembly module turns the call script into a frame
// (lib/web/ffl_web.cpp: each primitive's GLSL ES 3.00 program, uniforms and vertices), and this
// draws it in WebGL2 as ffl's core-profile drawer draws it in EGL. When the frame is drawn, the
// canvas's PNG goes into <img id="ffl-frame"> and the title becomes "ffl-ready", so that
// `chromium --headless --dump-dom` carries the frame; a failure shows a message on the page and
// titles it "ffl-error: ...".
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
  gl.attachShader(p, compile(gl, program.vertex, gl.VERTEX_SHADER, 'vertex'));
  gl.attachShader(p, compile(gl, program.fragment, gl.FRAGMENT_SHADER, 'fragment'));
  if (feedback) gl.transformFeedbackVaryings(p, ['ffl_v_front', 'ffl_v_back'], gl.INTERLEAVED_ATTRIBS);
  gl.linkProgram(p);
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
// returns the material attributes' locations (enabled per primitive).
function bindVertices(gl, frame) {
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const vertices = gl.createBuffer();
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
  return materialLocations;
}

// Every vertex's front and back colours as the per-vertex programs compute them, read back by
// transform feedback (nothing is rasterised): one "r,g,b,a,back_r,back_g,back_b,back_a" line each.
function readBackVertices(gl, frame) {
  const materialLocations = bindVertices(gl, frame);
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

  const materialLocations = bindVertices(gl, frame);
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
  return [...notes];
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
  const ffl = await createFfl();
  const frame = JSON.parse(ffl.ccall('ffl_web_frame', 'string', ['string', 'string', 'number', 'number'],
                                     [script, options.file, options.mode === 'per-fragment' ? 1 : 0, options.uber ? 1 : 0]));
  if (frame.error) return fail(frame.error);
  const vertexCount = frame.vertices.length / 11;
  if (vertexCount > options.max_vertices)
    return fail(vertexCount + ' vertices is more than this page draws (' + options.max_vertices + ')');
  if (options.mode === 'per-vertex') document.getElementById('ffl-vertices').textContent = readBackVertices(gl, frame);
  const notes = drawFrame(gl, frame, options.width, options.height);
  document.getElementById('ffl-notes').textContent = frame.warnings.concat(notes).join('\n');
  const debug = gl.getExtension('WEBGL_debug_renderer_info');
  document.getElementById('ffl-renderer').textContent = gl.getParameter(gl.VERSION) + ' | ' +
      (debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
  document.getElementById('ffl-frame').src = canvas.toDataURL('image/png');
  document.title = 'ffl-ready';
}

main().catch((e) => fail(String(e && e.message ? e.message : e)));
