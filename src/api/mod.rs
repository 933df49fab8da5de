//! GL commands, one file per area of the specification. Each command
//! validates everything first and changes state only when it succeeds.

mod begin_end;
mod fog;
mod get;
mod lighting;
mod lines_points;
mod matrix;
mod pixels;
mod raster_state;
mod teximage;
mod texture;

pub use begin_end::convert;
pub use get::GetKind;
pub use lines_points::{PointParam, MAX_LINE_WIDTH};
pub use pixels::BufferFormat;
pub use teximage::{ImageTarget, PixelData};
