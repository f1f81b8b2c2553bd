//! The colour tables of the heatmaps, defined once: the figures (SVG) and the page (through
//! wasm) colour a cell with the same function, so a curvature has the same colour in both.
//!
//! Sequential: viridis, matplotlib's perceptually uniform map (van der Walt and Smith), 16 stops
//! taken from its 256-entry table (every 17th entry, first to last). Diverging, for signed
//! curvature, white at 0: ColorBrewer's RdBu, 11 classes, blue for right turns, red for left.
//! Both interpolate linearly in sRGB between stops, rounding to the nearest integer.

/// An sRGB colour, 0-255 per channel.
pub type Rgb = [u8; 3];

pub const VIRIDIS: [Rgb; 16] = [
    [68, 1, 84],
    [72, 26, 108],
    [71, 47, 125],
    [65, 68, 135],
    [57, 86, 140],
    [49, 104, 142],
    [42, 120, 142],
    [35, 136, 142],
    [31, 152, 139],
    [34, 168, 132],
    [53, 183, 121],
    [84, 197, 104],
    [122, 209, 81],
    [165, 219, 54],
    [210, 226, 27],
    [253, 231, 37],
];

pub const DIVERGING: [Rgb; 11] = [
    [5, 48, 97],
    [33, 102, 172],
    [67, 147, 195],
    [146, 197, 222],
    [209, 229, 240],
    [247, 247, 247],
    [253, 219, 199],
    [244, 165, 130],
    [214, 96, 77],
    [178, 24, 43],
    [103, 0, 31],
];

/// The colour at position x (0 to stops.len() - 1) between `stops`.
fn between(stops: &[Rgb], x: f64) -> Rgb {
    let i = (x.floor().max(0.0) as usize).min(stops.len() - 2);
    let f = x - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    std::array::from_fn(|k| (f64::from(a[k]) + (f64::from(b[k]) - f64::from(a[k])) * f).round() as u8)
}

/// Viridis at t in [0, 1] (clamped; NaN gives the low end).
pub fn sequential(t: f64) -> Rgb {
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 };
    between(&VIRIDIS, t * (VIRIDIS.len() - 1) as f64)
}

/// RdBu at x in [-1, 1] (clamped; NaN gives the white centre).
pub fn diverging(x: f64) -> Rgb {
    let x = if x.is_finite() { x.clamp(-1.0, 1.0) } else { 0.0 };
    between(&DIVERGING, (x + 1.0) / 2.0 * (DIVERGING.len() - 1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_maps_hit_their_stops_and_clamp() {
        assert_eq!((sequential(0.0), sequential(1.0)), (VIRIDIS[0], VIRIDIS[15]));
        assert_eq!(sequential(7.0 / 15.0), VIRIDIS[7]);
        assert_eq!((sequential(-3.0), sequential(f64::NAN), sequential(9.0)), (VIRIDIS[0], VIRIDIS[0], VIRIDIS[15]));
        assert_eq!((diverging(0.0), diverging(f64::NAN)), ([247, 247, 247], [247, 247, 247]));
        assert_eq!((diverging(-1.0), diverging(1.0), diverging(2.0)), (DIVERGING[0], DIVERGING[10], DIVERGING[10]));
        // Halfway between the first two viridis stops: rounded per channel.
        assert_eq!(sequential(0.5 / 15.0), [70, 14, 96]);
    }
    /// Matplotlib's viridis (matplotlib/_cm_listed.py, `_viridis_data`), entries 0, 17, ..., 255
    /// as published: floats in [0, 1], written here from matplotlib 3.11, not from `VIRIDIS`.
    const MATPLOTLIB_VIRIDIS: [[f64; 3]; 16] = [
        [0.267004, 0.004874, 0.329415],
        [0.282656, 0.100196, 0.42216],
        [0.277134, 0.185228, 0.489898],
        [0.253935, 0.265254, 0.529983],
        [0.221989, 0.339161, 0.548752],
        [0.190631, 0.407061, 0.556089],
        [0.163625, 0.471133, 0.558148],
        [0.139147, 0.533812, 0.555298],
        [0.120565, 0.596422, 0.543611],
        [0.134692, 0.658636, 0.517649],
        [0.20803, 0.718701, 0.472873],
        [0.327796, 0.77398, 0.40664],
        [0.477504, 0.821444, 0.318195],
        [0.647257, 0.8584, 0.209861],
        [0.82494, 0.88472, 0.106217],
        [0.993248, 0.906157, 0.143936],
    ];

    #[test]
    fn viridis_is_matplotlibs_and_rdbu_is_colorbrewers_by_value() {
        for (k, want) in MATPLOTLIB_VIRIDIS.iter().enumerate() {
            let want: Rgb = want.map(|c| (c * 255.0).round() as u8);
            // Read through the function the heatmaps colour with, at each stop.
            assert_eq!(sequential(k as f64 / 15.0), want, "viridis entry {}", 17 * k);
        }
        // ColorBrewer's RdBu, 11 classes, as its hex codes (colorbrewer2.org).
        let rdbu = ["053061", "2166ac", "4393c3", "92c5de", "d1e5f0", "f7f7f7", "fddbc7", "f4a582", "d6604d", "b2182b", "67001f"];
        for (k, hex) in rdbu.iter().enumerate() {
            let want: Rgb = std::array::from_fn(|i| u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).unwrap());
            assert_eq!(diverging(k as f64 / 5.0 - 1.0), want, "RdBu class {k}");
        }
    }
}
