//! # deg-plot: deg's figures
//!
//! The general chart ([`figure`]: line charts in panels, axes, ticks, strokes), heat maps with
//! contour lines ([`heatmap`]) and the figures of a run ([`plot`]: the time series and the
//! loops of one cycle), drawn as SVG and PNG and written by [`files`] through `deg_sim::output`.

mod axis;
mod contour;
mod decimate;
pub mod figure;
pub mod files;
pub mod heatmap;
mod joins;
mod legend;
mod lines;
mod naming;
mod palette;
pub mod plot;
mod ticks;
