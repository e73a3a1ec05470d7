//! The scene, glTF and picture outputs: structure (a glTF 2.0 checker
//! written from the spec's rules) and content (positions and colours agree
//! with the kinematics).

use approx::assert_relative_eq;
use serde_json::Value;
use smact_bend::{Bend, BendAngle, Preset};
use smact_view::{PictureFormat, ViewOptions, build_scene, gltf_json, html_page, picture};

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
