//! glTF 2.0 export of the bent actuator (thesis Fig. 5.5 as a 3D model for
//! Blender or CAD): one `.gltf` JSON text with its binary buffer embedded as
//! a base64 data URI.
//!
//! Contents: a root node scaled by 1e-3 (the vertex data are in mm, glTF
//! units are metres; glTF's right-handed +Y-up frame is ours), one node per
//! disk placing a shared unit-cylinder mesh by its rigid motion, the
//! backbone as a tube mesh, and one tube mesh per fiber (named after the
//! fiber) with per-vertex colours of the segment strain (linear RGB, as glTF
//! requires). The root's `extras` carry psi, theta and every fiber's strain.

use nalgebra::{Point3, Vector3};
use serde_json::{Value, json};
use smact_bend::{Actuator, BendAngle, BentActuator};

use crate::colour::strain_colour;
use crate::scene::drawing_sizes;

const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
/// Sides of the tubes drawn for fibers and backbone.
const TUBE_SIDES: usize = 8;
/// Sides of the disk cylinders.
const DISK_SIDES: usize = 48;

/// Growing binary buffer with its views and accessors.
#[derive(Default)]
struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Builder {
    fn view(&mut self, bytes: &[u8], target: u32) -> usize {
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        self.views.push(json!({
            "buffer": 0, "byteOffset": offset, "byteLength": bytes.len(), "target": target
        }));
        self.views.len() - 1
    }

    fn vec3(&mut self, data: &[[f32; 3]], min_max: bool) -> usize {
        let bytes: Vec<u8> = data
            .iter()
            .flatten()
            .flat_map(|v| v.to_le_bytes())
            .collect();
        let view = self.view(&bytes, ARRAY_BUFFER);
        let mut acc = json!({
            "bufferView": view, "componentType": FLOAT, "count": data.len(), "type": "VEC3"
        });
        if min_max {
            let mut lo = [f32::INFINITY; 3];
            let mut hi = [f32::NEG_INFINITY; 3];
            for p in data {
                for k in 0..3 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            acc["min"] = json!(lo);
            acc["max"] = json!(hi);
        }
        self.accessors.push(acc);
        self.accessors.len() - 1
    }

    fn indices(&mut self, data: &[u32]) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, ELEMENT_ARRAY_BUFFER);
        self.accessors.push(json!({
            "bufferView": view, "componentType": UNSIGNED_INT, "count": data.len(), "type": "SCALAR"
        }));
        self.accessors.len() - 1
    }

    /// A triangle mesh primitive; returns its JSON.
    fn primitive(&mut self, mesh: &TriMesh, material: usize) -> Value {
        let pos = self.vec3(&mesh.positions, true);
        let nor = self.vec3(&mesh.normals, false);
        let idx = self.indices(&mesh.indices);
        let mut attributes = json!({ "POSITION": pos, "NORMAL": nor });
        if !mesh.colours.is_empty() {
            attributes["COLOR_0"] = json!(self.vec3(&mesh.colours, false));
        }
        json!({ "attributes": attributes, "indices": idx, "material": material, "mode": 4 })
    }
}

/// Triangle mesh data.
#[derive(Default)]
struct TriMesh {
    positions: Vec<[f32; 3]>,
    normals: Vec<[f32; 3]>,
    colours: Vec<[f32; 3]>,
    indices: Vec<u32>,
}

fn f3(v: Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

/// sRGB byte to linear RGB (glTF vertex colours are linear).
fn linear(c: u8) -> f32 {
    let s = f64::from(c) / 255.0;
    (if s <= 0.04045 {
        s / 12.92
    } else {
        ((s + 0.055) / 1.055).powf(2.4)
    }) as f32
}

impl TriMesh {
    /// Add an open tube of radius `r` from `a` to `b`, coloured `colour`.
    fn tube(&mut self, a: Point3<f64>, b: Point3<f64>, r: f64, colour: Option<[u8; 3]>) {
        let axis = b - a;
        let len = axis.norm();
        if len == 0.0 {
            return;
        }
        let dir = axis / len;
        // Any unit vector not parallel to dir, then an orthonormal pair.
        let helper = if dir.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let e1 = dir.cross(&helper).normalize();
        let e2 = dir.cross(&e1);
        let base = self.positions.len() as u32;
        for end in [a, b] {
            for k in 0..TUBE_SIDES {
                let phi = std::f64::consts::TAU * k as f64 / TUBE_SIDES as f64;
                let n = e1 * phi.cos() + e2 * phi.sin();
                self.positions.push(f3(end.coords + n * r));
                self.normals.push(f3(n));
                if let Some(c) = colour {
                    self.colours.push(c.map(linear));
                }
            }
        }
        let s = TUBE_SIDES as u32;
        for k in 0..s {
            let k1 = (k + 1) % s;
            self.indices.extend_from_slice(&[
                base + k,
                base + k1,
                base + s + k,
                base + k1,
                base + s + k1,
                base + s + k,
            ]);
        }
    }

    /// Unit cylinder: radius 1, height 1 along Y, centred, with caps.
    fn unit_cylinder() -> TriMesh {
        let mut m = TriMesh::default();
        let n = DISK_SIDES as u32;
        for y in [-0.5f32, 0.5] {
            for k in 0..DISK_SIDES {
                let phi = std::f64::consts::TAU * k as f64 / DISK_SIDES as f64;
                let (s, c) = (phi.sin() as f32, phi.cos() as f32);
                m.positions.push([c, y, s]);
                m.normals.push([c, 0.0, s]);
            }
        }
        for k in 0..n {
            let k1 = (k + 1) % n;
            m.indices
                .extend_from_slice(&[k, n + k, k1, k1, n + k, n + k1]);
        }
        for (y, ny) in [(-0.5f32, -1.0f32), (0.5, 1.0)] {
            let centre = m.positions.len() as u32;
            m.positions.push([0.0, y, 0.0]);
            m.normals.push([0.0, ny, 0.0]);
            for k in 0..DISK_SIDES {
                let phi = std::f64::consts::TAU * k as f64 / DISK_SIDES as f64;
                m.positions.push([phi.cos() as f32, y, phi.sin() as f32]);
                m.normals.push([0.0, ny, 0.0]);
            }
            for k in 0..n {
                let (a, b) = (centre + 1 + k, centre + 1 + (k + 1) % n);
                if ny > 0.0 {
                    m.indices.extend_from_slice(&[centre, b, a]);
                } else {
                    m.indices.extend_from_slice(&[centre, a, b]);
                }
            }
        }
        m
    }
}

/// glTF 2.0 JSON (with the embedded buffer) of the bent actuator.
///
/// ```
/// use smact_bend::{Bend, BendAngle, Preset};
/// let act = Preset::TwoPair.actuator();
/// let bent = act.bend(&Bend::from_degrees(90.0, BendAngle::Total(30.0))?)?;
/// let text = smact_view::gltf_json(&act, &bent, "two-pair");
/// let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
/// assert_eq!(doc["asset"]["version"], "2.0");
/// # Ok::<(), smact_bend::BendError>(())
/// ```
pub fn gltf_json(actuator: &Actuator, bent: &BentActuator, title: &str) -> String {
    let (thickness, fiber_r, _notch_r, backbone_r) = drawing_sizes(actuator);
    let range = bent
        .segment_strains()
        .iter()
        .fold(0.0f64, |m, s| m.max(s.abs()));
    let range = if range > 0.0 { range } else { 1e-3 };
    let mut b = Builder::default();
    let materials = json!([
        { "name": "disk", "pbrMetallicRoughness": { "baseColorFactor": [0.6, 0.65, 0.7, 0.6],
          "metallicFactor": 0.1, "roughnessFactor": 0.6 }, "alphaMode": "BLEND", "doubleSided": true },
        { "name": "backbone", "pbrMetallicRoughness": { "baseColorFactor": [0.03, 0.04, 0.05, 1.0],
          "metallicFactor": 0.0, "roughnessFactor": 0.8 } },
        { "name": "fiber (vertex colour = strain)", "pbrMetallicRoughness": {
          "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "metallicFactor": 0.2, "roughnessFactor": 0.45 } }
    ]);
    let mut meshes = Vec::new();
    let mut nodes = vec![Value::Null]; // root, filled in below
    let mut children = Vec::new();

    let cylinder = b.primitive(&TriMesh::unit_cylinder(), 0);
    meshes.push(json!({ "name": "disk", "primitives": [cylinder] }));
    for (i, (disk, pose)) in actuator.disks().iter().zip(bent.disk_poses()).enumerate() {
        let q = pose.rotation.quaternion();
        let r = disk.diameter_mm / 2.0;
        nodes.push(json!({
            "name": format!("disk {i}"), "mesh": 0,
            "translation": f3(pose.translation.vector),
            "rotation": [q.i, q.j, q.k, q.w],
            "scale": [r, thickness, r],
        }));
        children.push(nodes.len() - 1);
    }

    let mut backbone = TriMesh::default();
    for w in bent.backbone_polyline(8).windows(2) {
        backbone.tube(w[0], w[1], backbone_r, None);
    }
    let prim = b.primitive(&backbone, 1);
    meshes.push(json!({ "name": "backbone", "primitives": [prim] }));
    nodes.push(json!({ "name": "backbone", "mesh": meshes.len() - 1 }));
    children.push(nodes.len() - 1);

    let mut fiber_extras = serde_json::Map::new();
    for (f, fiber) in actuator.weave().fibers().iter().enumerate() {
        let mut tube = TriMesh::default();
        for j in 0..bent.segments_per_fiber() {
            let p = bent.notch_position(j, fiber.notches[j]);
            let q = bent.notch_position(j + 1, fiber.notches[j + 1]);
            tube.tube(
                p,
                q,
                fiber_r,
                Some(strain_colour(bent.segment_strain(f, j), range)),
            );
        }
        let prim = b.primitive(&tube, 2);
        meshes.push(json!({ "name": fiber.name, "primitives": [prim] }));
        nodes.push(json!({
            "name": format!("fiber {}", fiber.name), "mesh": meshes.len() - 1,
            "extras": { "strain": bent.fiber_strain(f) }
        }));
        children.push(nodes.len() - 1);
        fiber_extras.insert(fiber.name.clone(), json!(bent.fiber_strain(f)));
    }

    let bend = bent.bend();
    nodes[0] = json!({
        "name": format!("{title} (mm)"),
        "scale": [1e-3, 1e-3, 1e-3],
        "children": children,
        "extras": {
            "psi_deg": bend.axis_rad.to_degrees(),
            "theta_deg": bend.angle.value_rad().to_degrees(),
            "angle_kind": match bend.angle { BendAngle::Total(_) => "total", BendAngle::PerSegment(_) => "per segment" },
            "total_angle_deg": bent.total_angle_rad().to_degrees(),
            "fiber_strain": fiber_extras,
            "strain_colour_range": range,
        }
    });
    let doc = json!({
        "asset": { "version": "2.0", "generator": "smact-view" },
        "scene": 0,
        "scenes": [{ "name": title, "nodes": [0] }],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials,
        "accessors": b.accessors,
        "bufferViews": b.views,
        "buffers": [{
            "byteLength": b.bin.len(),
            "uri": format!("data:application/octet-stream;base64,{}", crate::base64::encode(&b.bin)),
        }],
    });
    serde_json::to_string(&doc).expect("glTF JSON serialises")
}
