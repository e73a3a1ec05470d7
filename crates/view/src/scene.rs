//! The data the 3D view draws: the bent actuator (thesis Chapter 5, Fig. 5.5)
//! at a sequence of angles from straight to the requested bend, computed by
//! `smact-bend`; the page only draws it.

use serde::Serialize;
use smact_bend::{Actuator, Bend, BendAngle, BentActuator};

use crate::colour::STOPS;
use crate::error::{Result, ViewError};

/// Options of the 3D scene.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewOptions {
    /// Title shown in the page. Default "smact bending actuator".
    pub title: String,
    /// Animation frames from straight to the bend, >= 1 (1 = the final pose
    /// only). Default 31.
    pub frames: usize,
    /// Backbone polyline pieces per segment, >= 1. Default 8.
    pub backbone_samples_per_segment: usize,
}

impl Default for ViewOptions {
    fn default() -> Self {
        ViewOptions {
            title: "smact bending actuator".into(),
            frames: 31,
            backbone_samples_per_segment: 8,
        }
    }
}

/// A disk's drawing data.
#[derive(Debug, Clone, Serialize)]
pub struct DiskShape {
    /// Diameter, mm.
    pub diameter_mm: f32,
}

/// A disk's rigid motion in one frame.
#[derive(Debug, Clone, Serialize)]
pub struct DiskPlacement {
    /// Centre, mm.
    pub position: [f32; 3],
    /// Rotation quaternion `[x, y, z, w]` (three.js / glTF order).
    pub quaternion: [f32; 4],
}

/// One fiber in one frame.
#[derive(Debug, Clone, Serialize)]
pub struct FiberFrame {
    /// Notch positions bottom to top, mm.
    pub points: Vec<[f32; 3]>,
    /// Strain change of each segment (dimensionless, negative = contracts).
    pub strains: Vec<f32>,
}

/// One animation frame.
#[derive(Debug, Clone, Serialize)]
pub struct Frame {
    /// The frame's bend angle in the user's kind (per segment or total), deg.
    pub theta_deg: f32,
    /// Every disk's placement.
    pub disks: Vec<DiskPlacement>,
    /// Every notch's position, flat, mm.
    pub notches: Vec<[f32; 3]>,
    /// The backbone polyline, mm.
    pub backbone: Vec<[f32; 3]>,
    /// Every fiber.
    pub fibers: Vec<FiberFrame>,
}

/// Everything the HTML view needs (serialised to JSON in the page).
#[derive(Debug, Clone, Serialize)]
pub struct Scene {
    /// Page title.
    pub title: String,
    /// Bending-axis angle psi, deg.
    pub psi_deg: f64,
    /// Final bend angle, deg, of the kind `angle_kind`.
    pub theta_deg: f64,
    /// `"total"` or `"per segment"`.
    pub angle_kind: String,
    /// A length that encloses the actuator, mm (grid size).
    pub size_mm: f64,
    /// Drawn disk thickness, mm.
    pub disk_thickness_mm: f64,
    /// Drawn fiber radius, mm.
    pub fiber_radius_mm: f64,
    /// Drawn notch marker radius, mm.
    pub notch_radius_mm: f64,
    /// Drawn backbone radius, mm.
    pub backbone_radius_mm: f64,
    /// Largest |segment strain| over all frames: the colour scale's ends.
    pub strain_range: f64,
    /// Colour-map stops `[t, r, g, b]`.
    pub colour_map: Vec<[f64; 4]>,
    /// Fiber names, in weave order.
    pub fiber_names: Vec<String>,
    /// Disk shapes, bottom to top.
    pub disks: Vec<DiskShape>,
    /// Frames from straight (first) to the requested bend (last).
    pub frames: Vec<Frame>,
}

fn p3(p: &nalgebra::Point3<f64>) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}

/// Drawing sizes derived from the geometry: (disk thickness, fiber radius,
/// notch radius, backbone radius), mm.
pub(crate) fn drawing_sizes(actuator: &Actuator) -> (f64, f64, f64, f64) {
    let d_max = actuator
        .disks()
        .iter()
        .map(|d| d.diameter_mm)
        .fold(0.0, f64::max);
    let gap_min = (0..actuator.segment_count())
        .map(|j| actuator.segment_length_mm(j))
        .fold(f64::INFINITY, f64::min);
    let thickness = (0.15 * gap_min).min(0.04 * d_max);
    let fiber = 0.02 * d_max;
    (thickness, fiber, 1.3 * fiber, 0.03 * d_max)
}

fn frame_of(actuator: &Actuator, bent: &BentActuator, theta_deg: f64, samples: usize) -> Frame {
    let disks = bent
        .disk_poses()
        .iter()
        .map(|p| {
            let q = p.rotation.quaternion();
            DiskPlacement {
                position: p3(&p.translation.vector.into()),
                quaternion: [q.i as f32, q.j as f32, q.k as f32, q.w as f32],
            }
        })
        .collect();
    let fibers = actuator
        .weave()
        .fibers()
        .iter()
        .enumerate()
        .map(|(f, fiber)| FiberFrame {
            points: fiber
                .notches
                .iter()
                .enumerate()
                .map(|(i, &k)| p3(&bent.notch_position(i, k)))
                .collect(),
            strains: (0..bent.segments_per_fiber())
                .map(|j| bent.segment_strain(f, j) as f32)
                .collect(),
        })
        .collect();
    Frame {
        theta_deg: theta_deg as f32,
        disks,
        notches: bent.notch_positions().iter().map(p3).collect(),
        backbone: bent.backbone_polyline(samples).iter().map(p3).collect(),
        fibers,
    }
}

/// Build the scene of `actuator` bent by `bend`, with frames from straight
/// to the bend.
pub fn build_scene(actuator: &Actuator, bend: &Bend, options: &ViewOptions) -> Result<Scene> {
    if options.frames == 0 {
        return Err(ViewError::Option {
            field: "frames",
            value: "0".into(),
            allowed: ">= 1",
        });
    }
    if options.backbone_samples_per_segment == 0 {
        return Err(ViewError::Option {
            field: "backbone_samples_per_segment",
            value: "0".into(),
            allowed: ">= 1",
        });
    }
    let theta = bend.angle.value_rad();
    let mut work = BentActuator::default();
    let mut frames = Vec::with_capacity(options.frames);
    let mut range: f64 = 0.0;
    for k in 0..options.frames {
        let frac = if options.frames == 1 {
            1.0
        } else {
            k as f64 / (options.frames - 1) as f64
        };
        let b = Bend {
            axis_rad: bend.axis_rad,
            angle: bend.angle.with_value(theta * frac),
        };
        actuator.bend_into(&b, &mut work)?;
        range = work
            .segment_strains()
            .iter()
            .fold(range, |m, s| m.max(s.abs()));
        frames.push(frame_of(
            actuator,
            &work,
            (theta * frac).to_degrees(),
            options.backbone_samples_per_segment,
        ));
    }
    let (disk_thickness_mm, fiber_radius_mm, notch_radius_mm, backbone_radius_mm) =
        drawing_sizes(actuator);
    let d_max = actuator
        .disks()
        .iter()
        .map(|d| d.diameter_mm)
        .fold(0.0, f64::max);
    Ok(Scene {
        title: options.title.clone(),
        psi_deg: bend.axis_rad.to_degrees(),
        theta_deg: theta.to_degrees(),
        angle_kind: match bend.angle {
            BendAngle::Total(_) => "total".into(),
            BendAngle::PerSegment(_) => "per segment".into(),
        },
        size_mm: actuator.length_mm().max(d_max),
        disk_thickness_mm,
        fiber_radius_mm,
        notch_radius_mm,
        backbone_radius_mm,
        // A straight actuator has no strain; keep the scale finite.
        strain_range: if range > 0.0 { range } else { 1e-3 },
        colour_map: STOPS
            .iter()
            .map(|&(t, r, g, b)| [t, r as f64, g as f64, b as f64])
            .collect(),
        fiber_names: actuator
            .weave()
            .fibers()
            .iter()
            .map(|f| f.name.clone())
            .collect(),
        disks: actuator
            .disks()
            .iter()
            .map(|d| DiskShape {
                diameter_mm: d.diameter_mm as f32,
            })
            .collect(),
        frames,
    })
}
