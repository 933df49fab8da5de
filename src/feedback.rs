//! Feedback (GL 1.5 §5.3): the feedback array's type, size and address,
//! the values written, and the sink through which primitive assembly
//! reports what survives clipping and culling in GL_SELECT and
//! GL_FEEDBACK mode instead of rasterizing it.
//!
//! As with selection, the values are kept here and handed over by
//! glRenderMode; the C layer copies them into the caller's array.

use crate::enums::{FeedbackType, RenderMode};
use crate::gl::*;
use crate::prim::PrimSink;
use crate::raster::setup::{slot, WinVert};
use crate::select::Selection;

/// Feedback state.
#[derive(Clone, Debug)]
pub struct Feedback {
    /// The size given to glFeedbackBuffer; None before the first call.
    pub size: Option<usize>,
    pub ty: FeedbackType,
    /// The address given to glFeedbackBuffer (GL_FEEDBACK_BUFFER_POINTER).
    pub pointer: usize,
    values: Vec<f32>,
    /// Values that would have been written; more than `size` = overflow.
    count: usize,
    /// A stipple restart no line has reported yet (`ModeSink::line`).
    reset_pending: bool,
}

impl Default for Feedback {
    fn default() -> Self {
        Feedback {
            size: None,
            ty: FeedbackType::D2,
            pointer: 0,
            values: Vec::new(),
            count: 0,
            reset_pending: false,
        }
    }
}

impl Feedback {
    /// glFeedbackBuffer's effect (validated by the caller).
    pub fn set_buffer(&mut self, size: usize, ty: FeedbackType, pointer: usize) {
        *self = Feedback {
            size: Some(size),
            ty,
            pointer,
            values: Vec::new(),
            count: 0,
            reset_pending: false,
        };
    }

    /// One value; past the array's end it only sets the overflow flag.
    pub fn token(&mut self, v: f32) {
        if self.count < self.size.unwrap_or(0) {
            self.values.push(v);
        }
        self.count += 1;
    }

    /// One vertex as table 5.2 lays it out for the feedback type: window
    /// x y z, clip w, RGBA, s t r q of unit 0.
    pub fn vertex(&mut self, win: [f32; 4], color: &[f32], tex: &[f32]) {
        use FeedbackType::*;
        self.token(win[0]);
        self.token(win[1]);
        if self.ty != D2 {
            self.token(win[2]);
        }
        if self.ty == D4ColorTexture {
            self.token(win[3]);
        }
        if matches!(self.ty, D3Color | D3ColorTexture | D4ColorTexture) {
            color.iter().for_each(|&c| self.token(c));
        }
        if matches!(self.ty, D3ColorTexture | D4ColorTexture) {
            tex.iter().for_each(|&t| self.token(t));
        }
    }

    /// glRenderMode while in feedback mode: the number of values (−1
    /// after an overflow) and the values; the array pointer is reset.
    pub fn finish(&mut self) -> (i32, Vec<f32>) {
        let n = if self.count > self.size.unwrap_or(0) {
            -1
        } else {
            self.count as i32
        };
        self.count = 0;
        (n, std::mem::take(&mut self.values))
    }
}

/// The render mode and the state of both non-rendering modes.
#[derive(Clone, Debug)]
pub struct RenderModes {
    pub mode: RenderMode,
    pub select: Selection,
    pub feedback: Feedback,
}

impl Default for RenderModes {
    fn default() -> Self {
        RenderModes {
            mode: RenderMode::Render,
            select: Selection::default(),
            feedback: Feedback::default(),
        }
    }
}

/// Primitives after clipping and culling, into the selection hit or the
/// feedback array.
pub struct ModeSink<'a> {
    pub modes: &'a mut RenderModes,
    /// Framebuffer height: assembly's window y grows downwards.
    pub fb_h: f32,
}

impl ModeSink<'_> {
    fn vertex(&mut self, w: &WinVert, a: &[f32]) {
        match self.modes.mode {
            RenderMode::Select => self.modes.select.hit(w.z),
            RenderMode::Feedback => {
                // The primary colour and unit 0's coordinates (§5.3); assembly
                // always carries unit 0 in feedback mode.
                let color = &a[slot::COLOR..slot::COLOR + 4];
                let tex = a
                    .get(slot::TEX..slot::TEX + 4)
                    .unwrap_or(&[0.0, 0.0, 0.0, 1.0]);
                let win = [w.x, self.fb_h - w.y, w.z, 1.0 / w.oow];
                self.modes.feedback.vertex(win, color, tex);
            }
            RenderMode::Render => {}
        }
    }

    fn token(&mut self, t: u32) {
        if self.modes.mode == RenderMode::Feedback {
            self.modes.feedback.token(t as f32);
        }
    }
}

impl PrimSink for ModeSink<'_> {
    fn point(&mut self, w: &WinVert, a: &[f32]) {
        self.token(GL_POINT_TOKEN);
        self.vertex(w, a);
    }

    /// §5.3: GL_LINE_RESET_TOKEN "only when the line stipple is reset".
    /// Mesa 22.3 reports it for the first edge of each LINE-mode outline
    /// that restarts the stipple (per triangle; once per quad, quad-strip
    /// pair and polygon; whether or not stippling is enabled), never for
    /// line primitives.
    fn line(&mut self, w: [&WinVert; 2], a: [&[f32]; 2], reset: bool) {
        let pending = std::mem::take(&mut self.modes.feedback.reset_pending);
        self.token(if reset || pending {
            GL_LINE_RESET_TOKEN
        } else {
            GL_LINE_TOKEN
        });
        self.vertex(w[0], a[0]);
        self.vertex(w[1], a[1]);
    }

    /// A LINE-mode triangle that restarts the stipple drew no edge: the
    /// next line reports GL_LINE_RESET_TOKEN (Mesa's draw_pipe_feedback
    /// keeps the flag until a line passes, whatever primitive it is).
    fn reset_pending(&mut self) {
        if self.modes.mode == RenderMode::Feedback {
            self.modes.feedback.reset_pending = true;
        }
    }

    /// Polygons arrive as the triangles assembly splits them into (§5.3
    /// allows feedback after that split; Mesa feeds back triangles too).
    fn triangle(&mut self, w: [&WinVert; 3], a: [&[f32]; 3]) {
        if self.modes.mode == RenderMode::Feedback {
            self.modes.feedback.token(GL_POLYGON_TOKEN as f32);
            self.modes.feedback.token(3.0);
        }
        for k in 0..3 {
            self.vertex(w[k], a[k]);
        }
    }
}
