//! GL commands, one file per area of the specification. Each command
//! validates everything first and changes state only when it succeeds.

mod accum;
mod arrays;
pub(crate) mod attrib;
mod begin_end;
mod buffers;
mod draw_pixels;
mod eval;
mod fog;
mod get;
mod index;
mod lighting;
mod lines_points;
mod matrix;
mod pixels;
mod polygon;
mod query;
mod raster_pos;
mod raster_state;
pub(crate) mod render_mode;
mod teximage;
mod texture;

pub use accum::{AccumBuffer, AccumOp};
pub use arrays::Elements;
pub use begin_end::convert;
pub use draw_pixels::PixelRect;
pub use get::GetKind;
pub use lines_points::{PointParam, MAX_LINE_WIDTH};
pub use pixels::{BufferChannel, BufferFormat};
pub use query::{QueryObjectParam, QueryParam, QueryTarget};
pub use raster_pos::RasterPos;
pub use teximage::{ImageTarget, PixelData};
