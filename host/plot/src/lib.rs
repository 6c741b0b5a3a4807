//! # deg-plot: deg's figures
//!
//! The general chart ([`figure`]: line charts in panels, axes, ticks, strokes), heat maps with
//! contour lines ([`heatmap`]) and the figures of a run ([`plot`]: the time series and the
//! loops of one cycle), drawn as SVG and PNG and written atomically (a failed figure leaves no
//! partial file).

mod axis;
mod contour;
mod decimate;
pub mod figure;
pub mod heatmap;
mod legend;
mod lines;
mod palette;
pub mod plot;
mod ticks;
