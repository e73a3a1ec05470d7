//! The strain colour map shared by the HTML view, glTF and picture:
//! diverging blue (contracts) - grey (unchanged) - red (stretched), on a
//! scale symmetric about zero.

/// Colour-map stops `(t, r, g, b)`, `t` in [0, 1]; `t = 0.5` is zero strain.
pub const STOPS: [(f64, u8, u8, u8); 5] = [
    (0.0, 33, 102, 172),
    (0.25, 103, 169, 207),
    (0.5, 200, 200, 200),
    (0.75, 239, 138, 98),
    (1.0, 178, 24, 43),
];

/// Colour of `strain` on a scale from `-range` (blue) to `+range` (red);
/// values beyond the range are clamped, `range <= 0` gives the mid grey.
///
/// ```
/// use smact_view::colour::strain_colour;
/// assert_eq!(strain_colour(0.0, 0.01), [200, 200, 200]);
/// assert_eq!(strain_colour(-0.01, 0.01), [33, 102, 172]);
/// assert_eq!(strain_colour(5.0, 0.01), [178, 24, 43]);
/// ```
pub fn strain_colour(strain: f64, range: f64) -> [u8; 3] {
    let t = if range > 0.0 && strain.is_finite() {
        (0.5 + 0.5 * strain / range).clamp(0.0, 1.0)
    } else {
        0.5
    };
    for w in STOPS.windows(2) {
        let (t0, r0, g0, b0) = w[0];
        let (t1, r1, g1, b1) = w[1];
        if t <= t1 {
            let f = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
            let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
            return [mix(r0, r1), mix(g0, g1), mix(b0, b1)];
        }
    }
    let (_, r, g, b) = STOPS[STOPS.len() - 1];
    [r, g, b]
}
