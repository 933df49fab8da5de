//! GL commands, one file per area of the specification. Each command
//! validates everything first and changes state only when it succeeds.

mod arrays;
pub(crate) mod attrib;
mod begin_end;
mod buffers;
mod fog;
mod get;
mod lighting;
mod matrix;
mod pixels;
mod raster_state;
pub(crate) mod render_mode;
mod teximage;
mod texture;

pub use arrays::Elements;
pub use begin_end::convert;
pub use get::GetKind;
pub use pixels::BufferFormat;
pub use teximage::{ImageTarget, PixelData};
