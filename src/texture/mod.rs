//! Texturing (GL 1.5 §3.8): internal formats, texture objects and their
//! completeness.
// Being wired into the commands and the rasterizer (issue 4); until then
// parts are unused.
#![allow(dead_code)]

pub mod format;
pub mod object;
