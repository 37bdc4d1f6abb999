//! How series are stroked: palette colours, dashes, markers.

use super::*;

/// Marker shapes, cycled per series.
#[derive(Clone, Copy, Debug)]
pub(super) enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
    TriangleDown,
    /// Hollow circle (legend of the steering axes).
    Ring,
}

pub(super) const MARKERS: [Marker; 5] = [
    Marker::Circle,
    Marker::Square,
    Marker::Triangle,
    Marker::Diamond,
    Marker::TriangleDown,
];

impl Marker {
    /// Polygon vertices relative to the marker centre, radius `r` [px].
    pub(super) fn vertices(self, r: i32) -> Vec<(i32, i32)> {
        match self {
            Marker::Circle | Marker::Ring => (0..12)
                .map(|k| {
                    let t = f64::from(k) * std::f64::consts::TAU / 12.0;
                    (
                        (f64::from(r) * t.cos()).round() as i32,
                        (f64::from(r) * t.sin()).round() as i32,
                    )
                })
                .collect(),
            Marker::Square => vec![(-r, -r), (r, -r), (r, r), (-r, r)],
            Marker::Triangle => vec![(0, -r - 1), (r + 1, r), (-r - 1, r)],
            Marker::TriangleDown => vec![(0, r + 1), (r + 1, -r), (-r - 1, -r)],
            Marker::Diamond => vec![(0, -r - 1), (r + 1, 0), (0, r + 1), (-r - 1, 0)],
        }
    }
}

/// How a series is stroked.
#[derive(Clone, Copy, Debug)]
pub(super) struct LineStyle {
    pub(super) color: RGBColor,
    pub(super) width: u32,
    pub(super) dashed: bool,
    pub(super) marker: Option<Marker>,
}

/// How one series is drawn where the default (its palette colour, solid,
/// 2 px, no markers) would let it hide another: curves that coincide get
/// different dash patterns, widths and markers, the one drawn first (the
/// lower) wider, so that it shows round the one on top.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Look {
    /// Dash and gap lengths [px]; `None`: solid.
    pub dash: Option<(u32, u32)>,
    /// Stroke width [px]; 0 keeps the default (2).
    pub width: u32,
    /// A marker (the series' shape) on every `n`-th point; 0: none.
    pub marker_every: usize,
}

impl Look {
    /// `st` (series `i`'s default) with this look: its width, dashed when
    /// it has a dash pattern, and the series' marker shape when it has
    /// markers (so its legend entry shows the same).
    pub(super) fn style(self, st: LineStyle, i: usize) -> LineStyle {
        LineStyle {
            width: if self.width > 0 { self.width } else { st.width },
            dashed: st.dashed || self.dash.is_some(),
            marker: if self.marker_every > 0 {
                Some(MARKERS[i % MARKERS.len()])
            } else {
                st.marker
            },
            ..st
        }
    }
}

/// Look `i` of `looks` (the default when there are fewer).
pub(super) fn look_of(looks: &[Look], i: usize) -> Look {
    looks.get(i).copied().unwrap_or_default()
}

/// Style of series `i`: palette colour; dashed on the second pass through
/// the palette.
pub(super) fn series_style(i: usize) -> LineStyle {
    LineStyle {
        color: PALETTE[i % PALETTE.len()],
        width: 2,
        dashed: (i / PALETTE.len()) % 2 == 1,
        marker: None,
    }
}

/// Stroke width of the wheels of steering-angle set `k` (later sets
/// thinner, so coinciding sets stay visible).
pub(super) fn wheel_width(k: usize) -> u32 {
    8u32.saturating_sub(3 * k as u32).max(2)
}
