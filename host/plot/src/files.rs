//! A figure's two files, SVG and PNG, both rendered in memory and handed to
//! [`deg_sim::output`], which writes them by its rules (staged, committed with the run's other
//! outputs). The PNG is encoded here rather than by plotters' file backend, so that a failed
//! write is the system's error on the named file, not a debug dump of the backend's.

use crate::figure::Paint;
use deg_sim::error::{DrawError, HostError, OutputError};
use deg_sim::output;
use image::ImageEncoder;
use plotters::prelude::*;
use std::io;
use std::path::Path;

/// Renders `figure` and writes it as `svg` and `png`.
pub fn write_svg_png<P: Paint>(svg: &Path, png: &Path, figure: &P) -> Result<(), HostError> {
    let size = figure.size();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        paint_on(&root, figure).map_err(|reason| draw_error(svg, reason))?;
    }
    output::write_file(svg, |w| w.write_all(text.as_bytes()))?;
    let mut pixels = vec![0u8; size.0 as usize * size.1 as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
        paint_on(&root, figure).map_err(|reason| draw_error(png, reason))?;
    }
    output::write_file(png, |w| encode_png(w, &pixels, size))
}

/// White ground, the figure, and the backend's finish.
fn paint_on<DB: DrawingBackend, P: Paint>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    figure: &P,
) -> Result<(), DrawError> {
    root.fill(&WHITE).map_err(DrawError::from_backend)?;
    figure.paint(root)?;
    root.present().map_err(DrawError::from_backend)
}

/// RGB pixels as PNG; an encoder's failure other than the writer's is reported as data.
fn encode_png(w: &mut dyn io::Write, pixels: &[u8], (width, height): (u32, u32)) -> io::Result<()> {
    image::codecs::png::PngEncoder::new(w)
        .write_image(pixels, width, height, image::ColorType::Rgb8)
        .map_err(|e| match e {
            image::ImageError::IoError(e) => e,
            other => io::Error::other(other.to_string()),
        })
}

fn draw_error(path: &Path, reason: DrawError) -> HostError {
    OutputError::Draw {
        name: path.display().to_string(),
        reason,
    }
    .into()
}
