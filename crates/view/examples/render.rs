//! Write the HTML view, glTF and pictures of a preset to a folder:
//! `cargo run -p smact-view --example render -- OUT_DIR [PRESET] [PSI_DEG] [THETA_DEG]`

use smact_bend::{Bend, BendAngle, Preset};
use smact_view::{PictureFormat, ViewOptions, build_scene, gltf_json, html_page, picture};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = std::path::PathBuf::from(args.first().map_or("out", String::as_str));
    let preset = Preset::from_name(args.get(1).map_or("three-pair", String::as_str))?;
    let psi: f64 = args.get(2).map_or(Ok(90.0), |s| s.parse())?;
    let theta: f64 = args.get(3).map_or(Ok(25.0), |s| s.parse())?;
    std::fs::create_dir_all(&out)?;
    let act = preset.actuator();
    let bend = Bend::from_degrees(psi, BendAngle::Total(theta))?;
    let bent = act.bend(&bend)?;
    let title = format!("{} preset", preset.name());
    let scene = build_scene(
        &act,
        &bend,
        &ViewOptions {
            title: title.clone(),
            ..ViewOptions::default()
        },
    )?;
    std::fs::write(out.join("bend.html"), html_page(&scene))?;
    std::fs::write(out.join("bend.gltf"), gltf_json(&act, &bent, &title))?;
    std::fs::write(
        out.join("bend.png"),
        picture(&act, &bent, &title, PictureFormat::Png)?,
    )?;
    std::fs::write(
        out.join("bend.svg"),
        picture(&act, &bent, &title, PictureFormat::Svg)?,
    )?;
    println!("wrote {}", out.display());
    Ok(())
}
