//! End-to-end tests of `smact material`.

use crate::util::*;

#[test]
fn material_show_csv_has_key_value_rows() {
    // The help promises "CSV (key, value)"; before the fix the CSV was only `#` comments.
    let out = smact()
        .args(["material", "show", "thesis-niti", "--format", "csv"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let mut rdr = csv::Reader::from_reader(out.stdout.as_slice());
    assert_eq!(rdr.headers().unwrap(), vec!["key", "value"]);
    let rows: Vec<(String, String)> = rdr
        .records()
        .map(|r| {
            let r = r.unwrap();
            (r[0].to_string(), r[1].to_string())
        })
        .collect();
    // Appendix A of the thesis: Af = 97.5 C, Ms = 72 C.
    assert!(rows.contains(&("af_c".into(), "97.5".into())), "{rows:?}");
    assert!(rows.contains(&("ms_c".into(), "72".into())), "{rows:?}");
}
