//! The scene, glTF and picture outputs: structure (a glTF 2.0 checker
//! written from the spec's rules) and content (positions and colours agree
//! with the kinematics).

use approx::assert_relative_eq;
use serde_json::Value;
use smact_bend::{Bend, BendAngle, Preset};
use smact_view::colour::{TIP_MARKER, heat_colour};
use smact_view::{
    PictureFormat, ViewOptions, build_scene, gltf_json, html_page, picture, picture_with_options,
};

/// Standard base64 decoder (RFC 4648), independent of the crate's encoder.
fn decode_base64(text: &str) -> Vec<u8> {
    let value = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => u32::from(c - b'A'),
            b'a'..=b'z' => u32::from(c - b'a') + 26,
            b'0'..=b'9' => u32::from(c - b'0') + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let bytes = text.as_bytes();
    assert_eq!(bytes.len() % 4, 0);
    let mut out = Vec::new();
    for chunk in bytes.chunks(4) {
        let pad = chunk.iter().filter(|&&c| c == b'=').count();
        let n = chunk
            .iter()
            .take(4 - pad)
            .fold(0u32, |acc, &c| (acc << 6) | value(c))
            << (6 * pad);
        let three = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&three[..3 - pad]);
    }
    out
}

fn floats(bin: &[u8], doc: &Value, accessor: usize) -> Vec<[f32; 3]> {
    let acc = &doc["accessors"][accessor];
    assert_eq!(acc["type"], "VEC3");
    assert_eq!(acc["componentType"], 5126);
    let view = &doc["bufferViews"][acc["bufferView"].as_u64().unwrap() as usize];
    let off = view["byteOffset"].as_u64().unwrap_or(0) as usize;
    let n = acc["count"].as_u64().unwrap() as usize;
    (0..n)
        .map(|i| {
            let f = |k: usize| {
                let at = off + 12 * i + 4 * k;
                f32::from_le_bytes(bin[at..at + 4].try_into().unwrap())
            };
            [f(0), f(1), f(2)]
        })
        .collect()
}

#[test]
fn gltf_is_structurally_valid_and_matches_the_pose() {
    let act = Preset::TwoPair.actuator();
    let bent = act
        .bend(&Bend::from_degrees(90.0, BendAngle::Total(30.0)).unwrap())
        .unwrap();
    let doc: Value = serde_json::from_str(&gltf_json(&act, &bent, "two-pair")).unwrap();
    assert_eq!(doc["asset"]["version"], "2.0");

    // One buffer, embedded; its declared length is the decoded length.
    let uri = doc["buffers"][0]["uri"].as_str().unwrap();
    let prefix = "data:application/octet-stream;base64,";
    assert!(uri.starts_with(prefix));
    let bin = decode_base64(&uri[prefix.len()..]);
    assert_eq!(
        doc["buffers"][0]["byteLength"].as_u64().unwrap() as usize,
        bin.len()
    );

    // Every view lies inside the buffer, 4-byte aligned.
    for v in doc["bufferViews"].as_array().unwrap() {
        let off = v["byteOffset"].as_u64().unwrap_or(0) as usize;
        let len = v["byteLength"].as_u64().unwrap() as usize;
        assert!(off % 4 == 0 && off + len <= bin.len());
    }
    // Every accessor fits in its view; POSITION min/max are the data's.
    for acc in doc["accessors"].as_array().unwrap() {
        let view = &doc["bufferViews"][acc["bufferView"].as_u64().unwrap() as usize];
        let elem = match acc["type"].as_str().unwrap() {
            "VEC3" => 12,
            "SCALAR" => 4,
            t => panic!("unexpected accessor type {t}"),
        };
        assert!(
            acc["count"].as_u64().unwrap() as usize * elem
                <= view["byteLength"].as_u64().unwrap() as usize
        );
    }
    for mesh in doc["meshes"].as_array().unwrap() {
        for prim in mesh["primitives"].as_array().unwrap() {
            let pos = prim["attributes"]["POSITION"].as_u64().unwrap() as usize;
            let pts = floats(&bin, &doc, pos);
            let acc = &doc["accessors"][pos];
            for k in 0..3 {
                let lo = pts.iter().map(|p| p[k]).fold(f32::INFINITY, f32::min);
                let hi = pts.iter().map(|p| p[k]).fold(f32::NEG_INFINITY, f32::max);
                assert_eq!(acc["min"][k].as_f64().unwrap() as f32, lo);
                assert_eq!(acc["max"][k].as_f64().unwrap() as f32, hi);
            }
            // Indices point at existing vertices; triangles come in threes.
            let idx = &doc["accessors"][prim["indices"].as_u64().unwrap() as usize];
            assert_eq!(idx["componentType"], 5125);
            let view = &doc["bufferViews"][idx["bufferView"].as_u64().unwrap() as usize];
            let off = view["byteOffset"].as_u64().unwrap() as usize;
            let n = idx["count"].as_u64().unwrap() as usize;
            assert_eq!(n % 3, 0);
            for i in 0..n {
                let v = u32::from_le_bytes(bin[off + 4 * i..off + 4 * i + 4].try_into().unwrap());
                assert!((v as usize) < pts.len());
            }
            assert!(
                prim["material"].as_u64().unwrap()
                    < doc["materials"].as_array().unwrap().len() as u64
            );
        }
    }

    // Root: mm to metres; children are the disks, the backbone and the fibers.
    let nodes = doc["nodes"].as_array().unwrap();
    assert_eq!(nodes[0]["scale"][0].as_f64().unwrap(), 1e-3);
    let children = nodes[0]["children"].as_array().unwrap();
    assert_eq!(
        children.len(),
        act.disks().len() + 1 + act.weave().fibers().len()
    );
    assert_relative_eq!(
        nodes[0]["extras"]["psi_deg"].as_f64().unwrap(),
        90.0,
        epsilon = 1e-12
    );

    // Disk nodes sit at the pose's centres: disk 1 at Eq. 5.4-5.5 with
    // t = 3 deg per segment (30 deg over 10 segments), d = 3 mm, toward +X.
    let t = 3f64.to_radians();
    let tr = &nodes[2]["translation"];
    // Tolerance: f32 storage of mm values ~1e-7 relative.
    assert_relative_eq!(
        tr[0].as_f64().unwrap(),
        3.0 * (1.0 - t.cos()) / t,
        epsilon = 1e-6
    );
    assert_relative_eq!(tr[1].as_f64().unwrap(), 3.0 * t.sin() / t, epsilon = 1e-6);

    // Fiber colours: A1 (0 deg, inside the bend toward +X) is blue, B1 red.
    for (name, bluish) in [("A1", true), ("B1", false)] {
        let node = nodes
            .iter()
            .find(|n| n["name"] == format!("fiber {name}"))
            .unwrap();
        let mesh = &doc["meshes"][node["mesh"].as_u64().unwrap() as usize];
        let col = prim_colours(&bin, &doc, &mesh["primitives"][0]);
        assert!(!col.is_empty());
        for c in col {
            assert_eq!(c[2] > c[0], bluish, "{name}: {c:?}");
        }
    }
}

fn prim_colours(bin: &[u8], doc: &Value, prim: &Value) -> Vec<[f32; 3]> {
    floats(
        bin,
        doc,
        prim["attributes"]["COLOR_0"].as_u64().unwrap() as usize,
    )
}

#[test]
fn scene_frames_run_from_straight_to_the_bend() {
    let act = Preset::ThreePair.actuator();
    let bend = Bend::from_degrees(45.0, BendAngle::PerSegment(2.0)).unwrap();
    let opts = ViewOptions {
        frames: 5,
        ..ViewOptions::default()
    };
    let scene = build_scene(&act, &bend, &opts).unwrap();
    assert_eq!(scene.frames.len(), 5);
    assert_eq!(scene.angle_kind, "per segment");
    // Straight first frame: zero strain; the frames' angles are 0, 0.5, ..., 2 deg.
    assert!(
        scene.frames[0]
            .fibers
            .iter()
            .all(|f| f.strains.iter().all(|&s| s == 0.0))
    );
    for (k, fr) in scene.frames.iter().enumerate() {
        assert_relative_eq!(fr.theta_deg, 0.5 * k as f32, epsilon = 1e-5);
        assert_eq!(fr.disks.len(), 11);
        assert_eq!(fr.fibers.len(), 6);
    }
    // Last frame = the bend itself.
    let bent = act.bend(&bend).unwrap();
    let last = scene.frames.last().unwrap();
    for f in 0..6 {
        for j in 0..10 {
            assert_relative_eq!(
                last.fibers[f].strains[j],
                bent.segment_strain(f, j) as f32,
                max_relative = 1e-6
            );
        }
    }
    let range = bent
        .segment_strains()
        .iter()
        .fold(0.0f64, |m, s| m.max(s.abs()));
    assert_relative_eq!(scene.strain_range, range, max_relative = 1e-12);
    assert!(
        build_scene(
            &act,
            &bend,
            &ViewOptions {
                frames: 0,
                ..ViewOptions::default()
            }
        )
        .is_err()
    );
}

#[test]
fn user_text_cannot_break_out_of_the_page() {
    let act = Preset::OnePair.actuator();
    let bend = Bend::from_degrees(90.0, BendAngle::Total(10.0)).unwrap();
    let opts = ViewOptions {
        title: "</script><script>alert(1)</script>".into(),
        frames: 2,
        ..ViewOptions::default()
    };
    let page = html_page(&build_scene(&act, &bend, &opts).unwrap());
    // Only the page's own two script elements close.
    assert_eq!(page.matches("</script>").count(), 2);
    assert!(!page.contains("<script>alert"));
    // Nothing refers to the network.
    assert!(!page.contains("src=\"http") && !page.contains("href=\"http"));
}

#[test]
fn picture_shows_both_strain_colours() {
    let act = Preset::OnePair.actuator();
    let bent = act
        .bend(&Bend::from_degrees(90.0, BendAngle::Total(30.0)).unwrap())
        .unwrap();
    let png = picture(&act, &bent, "one-pair", PictureFormat::Png).unwrap();
    let img = image::load_from_memory(&png).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (1200, 640));
    // Ends of the colour map: (33, 102, 172) contracting A1, (178, 24, 43)
    // stretched B1; fibers are drawn 3 px wide so each shows many pixels
    // near the ends of the scale (the colour bar adds a few too).
    let near =
        |p: &image::Rgb<u8>, c: [i32; 3]| (0..3).all(|k| (i32::from(p.0[k]) - c[k]).abs() < 30);
    let blue = img.pixels().filter(|p| near(p, [33, 102, 172])).count();
    let red = img.pixels().filter(|p| near(p, [178, 24, 43])).count();
    assert!(blue > 500 && red > 500, "blue {blue}, red {red}");
    let svg =
        String::from_utf8(picture(&act, &bent, "one-pair", PictureFormat::Svg).unwrap()).unwrap();
    assert!(svg.contains("psi = 90.0 deg") && svg.contains("theta = 30.00 deg"));
    assert_eq!(PictureFormat::from_path("x.SVG"), Some(PictureFormat::Svg));
    assert_eq!(PictureFormat::from_path("x.jpg"), None);
}

#[test]
fn heated_fibers_are_carried_by_name_and_checked() {
    let act = Preset::ThreePair.actuator();
    let bend = Bend::from_degrees(90.0, BendAngle::Total(30.0)).unwrap();
    let opts = ViewOptions {
        heated: vec![("B1".into(), 150.0), ("A1".into(), 80.0)],
        ..ViewOptions::default()
    };
    let scene = build_scene(&act, &bend, &opts).unwrap();
    for (name, t) in scene.fiber_names.iter().zip(&scene.fiber_temperatures_c) {
        let want = match name.as_str() {
            "A1" => Some(80.0),
            "B1" => Some(150.0),
            _ => None,
        };
        assert_eq!(*t, want, "{name}");
    }
    // From room temperature to the hottest fiber (at least 100 degC).
    assert_eq!(scene.heat_scale_c, [20.0, 150.0]);
    // In the page's JSON: numbers for heated fibers, null for the others.
    let page = html_page(&scene);
    assert!(page.contains("\"fiber_temperatures_c\":["));
    assert!(page.contains("null"));
    let none = build_scene(&act, &bend, &ViewOptions::default()).unwrap();
    assert!(none.fiber_temperatures_c.iter().all(Option::is_none));

    for (heated, part) in [
        (vec![("Z9".to_string(), 100.0)], "\"Z9\""),
        (
            vec![("A1".to_string(), 100.0), ("A1".to_string(), 90.0)],
            "listed twice",
        ),
        (vec![("A1".to_string(), f64::NAN)], "A1=NaN"),
    ] {
        let opts = ViewOptions {
            heated,
            ..ViewOptions::default()
        };
        let err = build_scene(&act, &bend, &opts).unwrap_err().to_string();
        assert!(err.starts_with("heated = ") && err.contains(part), "{err}");
        let bent = act.bend(&bend).unwrap();
        assert!(picture_with_options(&act, &bent, &opts, PictureFormat::Svg).is_err());
    }
}

#[test]
fn scene_camera_tip_and_scale_bar_follow_the_pose() {
    let act = Preset::ThreePair.actuator();
    for psi in [0.0, 37.6, 90.0, 200.0] {
        let bend = Bend::from_degrees(psi, BendAngle::Total(40.0)).unwrap();
        let scene = build_scene(&act, &bend, &ViewOptions::default()).unwrap();
        let v = nalgebra::Vector3::from(scene.view_direction);
        let u = nalgebra::Vector3::from(scene.bending_axis);
        let b = bend.bend_direction();
        // Looking along the bending axis, raised 15 deg: the bend
        // direction is perpendicular to the view (seen in full), and the
        // bend is to the screen's right (forward x up = b).
        assert_relative_eq!(v.norm(), 1.0, epsilon = 1e-12);
        assert_relative_eq!(v.dot(&b), 0.0, epsilon = 1e-12);
        assert_relative_eq!(v.dot(&u), 15f64.to_radians().cos(), epsilon = 1e-12);
        assert!(v.y < 0.0, "the camera looks down");
        let right = v.cross(&nalgebra::Vector3::y()).normalize();
        assert_relative_eq!(right.dot(&b), 1.0, epsilon = 1e-12);

        // The tip marker sits above the top disk's centre along its normal.
        let bent = act.bend(&bend).unwrap();
        let top = act.disks().len() - 1;
        let tip = nalgebra::Vector3::from(scene.frames.last().unwrap().tip.map(f64::from));
        let off = tip - bent.disk_centre(top).coords;
        assert_relative_eq!(
            off.normalize().dot(&bent.disk_normal(top)),
            1.0,
            epsilon = 1e-5
        );
        let first = scene.frames[0].tip;
        assert!(first[0].abs() < 1e-5 && first[2].abs() < 1e-5 && first[1] > 30.0);
        assert_eq!(scene.tip_marker_rgb, TIP_MARKER);

        // A 10 mm ruler on the ground in the bend plane, left of the base
        // (the bend goes right), clear of the 10 mm bottom disk.
        let bar = &scene.scale_bar;
        assert_eq!(bar.length_mm, 10.0);
        assert_eq!(bar.labels, ["0", "5", "10 mm"]);
        let (s, e) = (
            nalgebra::Vector3::from(bar.start),
            nalgebra::Vector3::from(bar.end),
        );
        assert_relative_eq!((e - s).norm(), 10.0, epsilon = 1e-9);
        assert_relative_eq!((e - s).normalize().dot(&b), 1.0, epsilon = 1e-12);
        assert!(s.y == 0.0 && e.y == 0.0 && s.dot(&u).abs() < 1e-12);
        assert!(e.dot(&b) <= -5.0);
    }
}

#[test]
fn picture_marks_heated_fibers_the_tip_and_the_scale() {
    let act = Preset::ThreePair.actuator();
    let bent = act
        .bend(&Bend::from_degrees(90.0, BendAngle::Total(30.0)).unwrap())
        .unwrap();
    let opts = ViewOptions {
        title: "three-pair".into(),
        heated: vec![("A1".into(), 120.0), ("B2".into(), 60.0)],
        ..ViewOptions::default()
    };
    let svg =
        String::from_utf8(picture_with_options(&act, &bent, &opts, PictureFormat::Svg).unwrap())
            .unwrap();
    // Each heated fiber labelled in both views and in the legend line.
    for text in ["A1 120 \u{b0}C", "B2 60 \u{b0}C"] {
        assert_eq!(svg.matches(text).count(), 3, "{text}");
    }
    assert!(svg.contains("heated fibers (halo colour = temperature, 20-120 \u{b0}C scale)"));
    // The scale bar's labels in both views.
    assert_eq!(svg.matches("\n10 mm\n").count(), 2);
    // Without heated fibers: no labels, no legend line (and `picture` is
    // the same picture with nothing heated).
    let plain =
        String::from_utf8(picture(&act, &bent, "three-pair", PictureFormat::Svg).unwrap()).unwrap();
    assert!(!plain.contains("\u{b0}C"));
    assert!(plain.contains("\n10 mm\n"));

    let png = picture_with_options(&act, &bent, &opts, PictureFormat::Png).unwrap();
    let img = image::load_from_memory(&png).unwrap().to_rgb8();
    let count = |c: [u8; 3], tol: i32| {
        img.pixels()
            .filter(|p| (0..3).all(|k| (i32::from(p.0[k]) - i32::from(c[k])).abs() <= tol))
            .count()
    };
    // The tip marker: two dots of radius 6 px, ~110 px each.
    let tip = count(TIP_MARKER, 10);
    assert!((150..400).contains(&tip), "tip marker pixels: {tip}");
    // B2's halo (60 degC on 20-120 degC), drawn at 80 % opacity over the
    // white ground, in both views, 10 px wide (3.5 px each side of the
    // 3 px fiber) along a ~35 mm zigzag fiber: thousands of pixels.
    let halo =
        heat_colour(60.0, [20.0, 120.0]).map(|c| (0.8 * f64::from(c) + 0.2 * 255.0).round() as u8);
    let b2 = count(halo, 12);
    eprintln!("tip marker {tip} px, B2 halo {b2} px");
    assert!(b2 > 2000, "B2 halo pixels: {b2}");
}
