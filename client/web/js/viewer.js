// The three.js model viewer: the normalized mesh (unit sphere at the origin, as the server analyses it),
// per-vertex colours, the viewpoint sphere of radius 3 around it, and camera flights between viewpoints.
// Positions given to it (viewpoints, camera stops) are in the model's frame; the model stands on its
// up axis in the viewer's world (three.js +Y up), and a mesh may be turned further (a match turned
// onto its query by the registration's rotation).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { viridis, normalize_values, quantile_range } from './colormap.js';
import { world_rotation } from './up_axis.js';

const PLAIN_COLOR = new THREE.Color().setRGB(0.78, 0.78, 0.8, THREE.SRGBColorSpace);
/// Half the field of view that just encloses the unit sphere seen from distance 3 (server camera).
const VIEWPOINT_RADIUS = 3;
const FOV_DEGREES = (2 * Math.asin(1 / VIEWPOINT_RADIUS) * 180) / Math.PI;
const SPHERE_VIEW_DISTANCE = 3.2 * VIEWPOINT_RADIUS;

/// A camera "up" that is never parallel to the viewing direction: world +Y, or -Z when looking
/// straight along Y (the server's cameras do the same, so pictures and viewer agree).
function up_for(direction) {
  return Math.abs(direction.clone().normalize().y) > 0.999 ? new THREE.Vector3(0, 0, -1) : new THREE.Vector3(0, 1, 0);
}

/// A THREE.Matrix4 of a row-major 3x3 matrix.
function matrix4_of(m) {
  return new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
}

/// How much of the view the framed model fills (1 = touching the edges).
const FRAME_FILL = 0.9;
/// Markers nearer the camera than this are not drawn (they would fill the view).
const MARKER_CLEARANCE = 1.2;

/// The point a fraction t along the great-circle arc from a to b, with the radius interpolated.
function arc_point(a, b, t) {
  const ra = a.length();
  const rb = b.length();
  const ua = a.clone().normalize();
  const ub = b.clone().normalize();
  const angle = Math.acos(Math.max(-1, Math.min(1, ua.dot(ub))));
  let direction;
  if (angle < 1e-6) {
    direction = ua;
  } else if (Math.PI - angle < 1e-3) {
    // Opposite points: go round through an axis perpendicular to a.
    const axis = new THREE.Vector3().crossVectors(ua, up_for(ua)).normalize();
    direction = ua.clone().applyAxisAngle(axis, angle * t);
  } else {
    const s = Math.sin(angle);
    direction = ua.multiplyScalar(Math.sin((1 - t) * angle) / s).add(ub.multiplyScalar(Math.sin(t * angle) / s));
  }
  return direction.normalize().multiplyScalar(ra + (rb - ra) * t);
}

/// Far enough to see the whole viewpoint sphere (radius 3, markers included) with the server's field
/// of view: sin(half angle) = 1/3, so 3.2 * 3.

const ease = (t) => (t < 0.5 ? 2 * t * t : 1 - 2 * (1 - t) * (1 - t));

export class Viewer {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x1d2330);
    this.canvas = this.renderer.domElement;
    this.canvas.tabIndex = 0;
    this.canvas.setAttribute('aria-label', '3D view of the model: drag to orbit, wheel to zoom, click a viewpoint to look from it');
    container.append(this.canvas);

    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(FOV_DEGREES, 1, 0.05, 100);
    this.camera.position.set(0, 0, SPHERE_VIEW_DISTANCE);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.1));
    this.headlight = new THREE.DirectionalLight(0xffffff, 1.6);
    this.camera.add(this.headlight);
    this.scene.add(this.camera);
    // model_root stands the model on its up axis; mesh_holder turns the mesh alone.
    this.model_root = new THREE.Group();
    this.mesh_holder = new THREE.Group();
    this.model_root.add(this.mesh_holder);
    this.scene.add(this.model_root);

    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.enableDamping = false;
    this.controls.minDistance = 1.05;
    this.controls.maxDistance = 30;
    this.controls.listenToKeyEvents(this.canvas);
    this.controls.addEventListener('change', () => {
      this.request_render();
      if (this.on_camera_change) this.on_camera_change(this);
    });
    this.controls.addEventListener('start', () => {
      this.stop_animation();
      this.framed = false;
    });

    this.mesh = null;
    this.sphere_visible = true;
    this.markers = null;
    this.best_ring_matrices = [];
    this.marker_camera = null;
    this.best_markers = null;
    this.viewpoints = [];
    this.on_viewpoint_click = null;
    this.on_camera_change = null;
    this.animation = null;
    this.framed = false;
    this.render_pending = false;
    this.setup_picking();
    this.resize_observer = new ResizeObserver(() => this.resize());
    this.resize_observer.observe(container);
    this.resize();
  }

  dispose() {
    this.stop_animation();
    this.resize_observer.disconnect();
    this.controls.dispose();
    this.renderer.dispose();
    this.canvas.remove();
  }

  resize() {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    // A framed view stays framed in a wider or narrower viewer.
    if (this.framed && !this.animation && this.mesh) {
      const direction = this.camera.position.clone().normalize();
      this.camera.position.copy(direction.multiplyScalar(this.framing_distance(direction)));
      this.controls.update();
    }
    this.render();
  }

  request_render() {
    if (this.render_pending) return;
    this.render_pending = true;
    requestAnimationFrame(() => {
      this.render_pending = false;
      this.render();
    });
  }

  render() {
    this.hide_markers_near_camera();
    this.renderer.render(this.scene, this.camera);
  }

  /// Markers the camera is about to pass through would cover the view: those nearer than
  /// MARKER_CLEARANCE are drawn at zero size until the camera moves away.
  hide_markers_near_camera() {
    if (!this.markers || !this.markers.visible) return;
    const camera = this.camera.position;
    if (this.marker_camera && this.marker_camera.equals(camera)) return;
    this.marker_camera = camera.clone();
    this.model_root.updateMatrixWorld(true);
    // The markers live in the model's frame: bring the camera there once.
    const local_camera = camera.clone().applyMatrix4(this.model_root.matrixWorld.clone().invert());
    const matrix = new THREE.Matrix4();
    const zero = new THREE.Matrix4().makeScale(0, 0, 0);
    const point = new THREE.Vector3();
    const near = (position) => point.fromArray(position).distanceTo(local_camera) < MARKER_CLEARANCE;
    this.viewpoints.forEach((viewpoint, i) => {
      if (near(viewpoint.position)) this.markers.setMatrixAt(i, zero);
      else this.markers.setMatrixAt(i, matrix.makeTranslation(...viewpoint.position));
    });
    this.markers.instanceMatrix.needsUpdate = true;
    this.best_ring_matrices.forEach(({ position, matrix: ring }, rank) => {
      this.best_markers.setMatrixAt(rank, near(position) ? zero : ring);
    });
    this.best_markers.instanceMatrix.needsUpdate = true;
  }

  /// Shows an indexed geometry normalized by the server's enclosing sphere {center:[x,y,z], radius}.
  set_mesh(geometry, sphere) {
    if (this.mesh) {
      this.mesh_holder.remove(this.mesh);
      this.mesh.geometry.dispose();
    }
    const center = new THREE.Vector3().fromArray(sphere.center);
    geometry.translate(-center.x, -center.y, -center.z);
    geometry.scale(1 / sphere.radius, 1 / sphere.radius, 1 / sphere.radius);
    const count = geometry.attributes.position.count;
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(count * 3), 3));
    const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.mesh = new THREE.Mesh(geometry, material);
    this.mesh_holder.add(this.mesh);
    this.set_vertex_values(null);
  }

  /// Stands the model on its up axis ("+Y" ...): that axis points up in the view.
  set_up_axis(name) {
    this.model_root.setRotationFromMatrix(matrix4_of(world_rotation(name)));
    this.model_root.updateMatrixWorld(true);
    this.up_axis = name;
    this.request_render();
  }

  /// Turns the mesh (not the viewpoint sphere) by a row-major 3x3 rotation in the model's frame.
  set_mesh_rotation(m) {
    // Set as a matrix, not a quaternion: a registration with mirrors allowed may reflect.
    this.mesh_holder.matrixAutoUpdate = false;
    this.mesh_holder.matrix.copy(matrix4_of(m));
    this.model_root.updateMatrixWorld(true);
    this.request_render();
  }

  /// A point of the model's frame in the viewer's world.
  to_world(position) {
    this.model_root.updateMatrixWorld(true);
    return new THREE.Vector3().fromArray(position).applyMatrix4(this.model_root.matrixWorld);
  }

  /// The camera distance along the world direction `direction` (unit) at which the mesh fills the
  /// view (FRAME_FILL of its height or width, whichever is tighter), looking at the origin.
  framing_distance(direction, aspect = this.camera.aspect) {
    if (!this.mesh) return VIEWPOINT_RADIUS;
    const w = direction.clone().normalize();
    const up = up_for(w);
    const right = new THREE.Vector3().crossVectors(up, w).normalize();
    const true_up = new THREE.Vector3().crossVectors(w, right);
    const tan_v = Math.tan((FOV_DEGREES * Math.PI) / 360) * FRAME_FILL;
    const tan_h = tan_v * aspect;
    const position = this.mesh.geometry.attributes.position;
    this.mesh.updateMatrixWorld(true);
    const to_world = this.mesh.matrixWorld;
    const p = new THREE.Vector3();
    let distance = 0;
    for (let i = 0; i < position.count; ++i) {
      p.fromBufferAttribute(position, i).applyMatrix4(to_world);
      const z = p.dot(w);
      distance = Math.max(distance, z + Math.abs(p.dot(true_up)) / tan_v, z + Math.abs(p.dot(right)) / tan_h);
    }
    return Math.max(distance, 1.05);
  }

  /// Where the camera goes to look from a model-frame position with the mesh framed.
  framed_position(position) {
    const direction = this.to_world(position).normalize();
    return direction.multiplyScalar(this.framing_distance(direction));
  }

  get vertex_count() {
    return this.mesh ? this.mesh.geometry.attributes.position.count : 0;
  }

  /// Colours vertex i by values[i] over `range` (clamped) through `map` (viridis unless given),
  /// interpolated across triangles; null gives plain shading.
  set_vertex_values(values, range = values ? quantile_range(values) : null, map = viridis) {
    const colors = this.mesh.geometry.attributes.color;
    const normalized = values ? normalize_values(values, range) : null;
    const color = new THREE.Color();
    for (let i = 0; i < this.vertex_count; ++i) {
      if (normalized) color.setRGB(...map(normalized[i]), THREE.SRGBColorSpace);
      else color.copy(PLAIN_COLOR);
      colors.setXYZ(i, color.r, color.g, color.b);
    }
    colors.needsUpdate = true;
    this.request_render();
  }

  /// Draws the viewpoint sphere: one marker per viewpoint [{id, position}] coloured by `values`,
  /// best views (ids, in rank order) as larger white-ringed markers.
  set_viewpoints(viewpoints, values, best_ids = []) {
    for (const object of [this.markers, this.best_markers]) {
      if (object) {
        this.model_root.remove(object);
        object.geometry.dispose();
      }
    }
    this.viewpoints = viewpoints;
    const spacing = Math.sqrt((4 * Math.PI * VIEWPOINT_RADIUS * VIEWPOINT_RADIUS) / Math.max(viewpoints.length, 1));
    const marker_radius = Math.min(0.05, 0.12 * spacing);
    const geometry = new THREE.SphereGeometry(marker_radius, 10, 8);
    this.markers = new THREE.InstancedMesh(geometry, new THREE.MeshBasicMaterial(), viewpoints.length);
    const matrix = new THREE.Matrix4();
    viewpoints.forEach((viewpoint, i) => {
      matrix.makeTranslation(viewpoint.position[0], viewpoint.position[1], viewpoint.position[2]);
      this.markers.setMatrixAt(i, matrix);
    });
    this.markers.visible = this.sphere_visible;
    this.model_root.add(this.markers);

    const by_id = new Map(viewpoints.map((viewpoint, i) => [viewpoint.id, i]));
    const best = best_ids.filter((id) => by_id.has(id));
    const ring = new THREE.TorusGeometry(marker_radius * 1.8, marker_radius * 0.22, 6, 24);
    this.best_markers = new THREE.InstancedMesh(ring, new THREE.MeshBasicMaterial({ color: 0xffffff }), Math.max(best.length, 1));
    this.best_markers.count = best.length;
    this.best_ring_matrices = best.map((id, rank) => {
      const position = new THREE.Vector3().fromArray(viewpoints[by_id.get(id)].position);
      const orientation = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), position.clone().normalize());
      const ring = new THREE.Matrix4().compose(position, orientation, new THREE.Vector3(1, 1, 1));
      this.best_markers.setMatrixAt(rank, ring);
      return { position: viewpoints[by_id.get(id)].position, matrix: ring };
    });
    this.marker_camera = null;
    this.best_markers.visible = this.sphere_visible;
    this.model_root.add(this.best_markers);
    this.set_viewpoint_values(values);
  }

  /// Colours the viewpoint markers by `values` over `range` through `map` (viridis unless given).
  set_viewpoint_values(values, range = undefined, map = viridis) {
    if (!this.markers) return;
    const normalized = normalize_values(values, range);
    const color = new THREE.Color();
    normalized.forEach((t, i) => {
      const rgb = map(t);
      this.markers.setColorAt(i, color.setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace));
    });
    if (this.markers.instanceColor) this.markers.instanceColor.needsUpdate = true;
    this.request_render();
  }

  set_sphere_visible(visible) {
    this.sphere_visible = visible;
    this.marker_camera = null;
    if (this.markers) this.markers.visible = visible;
    if (this.best_markers) this.best_markers.visible = visible;
    this.request_render();
  }

  setup_picking() {
    const raycaster = new THREE.Raycaster();
    let down = null;
    this.canvas.addEventListener('pointerdown', (event) => { down = { x: event.clientX, y: event.clientY }; });
    this.canvas.addEventListener('pointerup', (event) => {
      if (!down || Math.hypot(event.clientX - down.x, event.clientY - down.y) > 4) return;
      down = null;
      if (!this.markers || !this.markers.visible || !this.on_viewpoint_click) return;
      const rect = this.canvas.getBoundingClientRect();
      const pointer = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1,
        -((event.clientY - rect.top) / rect.height) * 2 + 1);
      raycaster.setFromCamera(pointer, this.camera);
      const hit = raycaster.intersectObject(this.markers, false)[0];
      if (hit && hit.instanceId !== undefined) this.on_viewpoint_click(this.viewpoints[hit.instanceId]);
    });
  }

  /// Where viewpoint i lands on the canvas in CSS pixels (null when behind the camera): for tests and hints.
  viewpoint_screen_position(index) {
    const p = this.to_world(this.viewpoints[index].position).project(this.camera);
    if (p.z > 1) return null;
    const rect = this.canvas.getBoundingClientRect();
    return { x: ((p.x + 1) / 2) * rect.width, y: ((1 - p.y) / 2) * rect.height };
  }

  /// Puts the camera at a world position, looking at the origin.
  place_camera(position) {
    this.camera.position.copy(position);
    this.camera.up.copy(up_for(position));
    this.camera.lookAt(0, 0, 0);
    this.controls.target.set(0, 0, 0);
    this.controls.update();
    this.render();
    if (this.on_camera_change) this.on_camera_change(this);
  }

  /// Looks from the model-frame `position` with the mesh framed to fill the view.
  look_from(position) {
    this.place_camera(this.framed_position(position));
    this.framed = true;
  }

  /// Puts the camera on the ray from the origin through the model-frame `position`, at `scale`
  /// times its distance.
  place_camera_at(position, scale = 1) {
    this.place_camera(this.to_world(position).multiplyScalar(scale));
  }

  /// Stops a flight where it is and frames the mesh from that direction.
  settle() {
    this.stop_animation();
    const direction = this.camera.position.clone().normalize();
    this.place_camera(direction.multiplyScalar(this.framing_distance(direction)));
    this.framed = true;
  }

  /// Copies another viewer's camera (two viewers side by side turn together).
  copy_camera(other) {
    this.camera.position.copy(other.camera.position);
    this.camera.up.copy(other.camera.up);
    this.camera.quaternion.copy(other.camera.quaternion);
    this.controls.target.copy(other.controls.target);
    this.request_render();
  }

  stop_animation() {
    if (this.animation) {
      cancelAnimationFrame(this.animation.frame);
      this.animation.resolve(false);
      this.animation = null;
    }
  }

  /// Flies the camera through model-frame positions ([x,y,z] each) along great circles, each stop
  /// framed to fill the view (or at the position itself with framed: false); resolves true when the
  /// flight completes, false when interrupted. `on_step(i)` is called on reaching position i.
  async fly_through(positions, { seconds_per_leg = 1.2, on_step = null, framed = true } = {}) {
    const completed = await this.fly_through_world(positions.map((p) => (framed ? this.framed_position(p) : this.to_world(p))),
      { seconds_per_leg, on_step });
    this.framed = completed && framed;
    return completed;
  }

  /// The same flight through world positions (THREE.Vector3).
  fly_through_world(world_positions, { seconds_per_leg = 1.2, on_step = null } = {}) {
    this.stop_animation();
    this.framed = false;
    const stops = [this.camera.position.clone(), ...world_positions];
    return new Promise((resolve) => {
      const start = performance.now();
      const step = () => {
        const elapsed = (performance.now() - start) / 1000 / seconds_per_leg;
        const leg = Math.min(Math.floor(elapsed), stops.length - 2);
        const t = Math.min(elapsed - leg, 1);
        this.place_camera(arc_point(stops[leg], stops[leg + 1], ease(t)));
        if (this.animation && leg !== this.animation.leg) {
          if (on_step && this.animation.leg >= 0) on_step(this.animation.leg);
          this.animation.leg = leg;
        }
        if (elapsed >= stops.length - 1) {
          if (on_step) on_step(stops.length - 2);
          this.animation = null;
          resolve(true);
          return;
        }
        this.animation.frame = requestAnimationFrame(step);
      };
      this.animation = { resolve, frame: 0, leg: -1 };
      this.animation.frame = requestAnimationFrame(step);
    });
  }

  /// Renders the mesh alone from a viewpoint position into a PNG data URL (for the best-views gallery).
  snapshot(position, width = 240, height = 180) {
    const camera = new THREE.PerspectiveCamera(FOV_DEGREES, width / height, 0.05, 100);
    const direction = this.to_world(position).normalize();
    const p = direction.multiplyScalar(this.framing_distance(direction, width / height));
    camera.position.copy(p);
    camera.up.copy(up_for(p));
    camera.lookAt(0, 0, 0);
    const light = new THREE.DirectionalLight(0xffffff, 1.6);
    camera.add(light);
    this.scene.add(camera);
    const marker_visibility = [this.markers, this.best_markers].map((m) => m && m.visible);
    this.set_sphere_visible(false);
    this.headlight.visible = false;
    const target = new THREE.WebGLRenderTarget(width, height, { colorSpace: THREE.SRGBColorSpace });
    this.renderer.setRenderTarget(target);
    this.renderer.render(this.scene, camera);
    const pixels = new Uint8Array(width * height * 4);
    this.renderer.readRenderTargetPixels(target, 0, 0, width, height, pixels);
    this.renderer.setRenderTarget(null);
    target.dispose();
    this.scene.remove(camera);
    this.headlight.visible = true;
    if (this.markers) this.markers.visible = marker_visibility[0];
    if (this.best_markers) this.best_markers.visible = marker_visibility[1];
    this.render();

    // Render targets are read bottom row first: flip into a 2D canvas.
    const canvas = document.createElement('canvas');
    canvas.width = width;
    canvas.height = height;
    const context = canvas.getContext('2d');
    const image = context.createImageData(width, height);
    for (let row = 0; row < height; ++row) {
      image.data.set(pixels.subarray(row * width * 4, (row + 1) * width * 4), (height - 1 - row) * width * 4);
    }
    context.putImageData(image, 0, 0);
    return canvas.toDataURL('image/png');
  }
}

export { VIEWPOINT_RADIUS, FOV_DEGREES, SPHERE_VIEW_DISTANCE };
