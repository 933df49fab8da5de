//! glRenderMode, selection (GL 1.5 §5.2) and feedback (§5.3) commands:
//! glSelectBuffer, the name stack, glFeedbackBuffer, glPassThrough.
//!
//! The name stack commands and glPassThrough are compiled into display
//! lists; glRenderMode, glSelectBuffer and glFeedbackBuffer are executed
//! immediately (GL 1.5 §5.4).

use crate::context::Context;
use crate::dlist::compile;
use crate::enums::{FeedbackType, RenderMode};
use crate::error::{Error, GlResult};
use crate::gl::*;
use crate::select::MAX_NAME_STACK_DEPTH;

/// The values of the mode glRenderMode left, for the caller's array.
#[derive(Clone, Debug, PartialEq)]
pub enum ModeValues {
    /// Leaving GL_RENDER: nothing.
    None,
    /// Leaving GL_SELECT: the hit records, for the array at `pointer`.
    Select { pointer: usize, values: Vec<u32> },
    /// Leaving GL_FEEDBACK: the feedback values, for the array at `pointer`.
    Feedback { pointer: usize, values: Vec<f32> },
}

/// What glRenderMode returns: the count (0 from GL_RENDER, hit records
/// from GL_SELECT, values from GL_FEEDBACK; −1 after an overflow) and the
/// values written in the mode left.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderModeResult {
    pub count: i32,
    pub values: ModeValues,
}

impl Context {
    /// glRenderMode. GL_INVALID_OPERATION inside glBegin/glEnd, or for
    /// GL_SELECT / GL_FEEDBACK before glSelectBuffer / glFeedbackBuffer
    /// was called (an erroring call changes nothing and returns 0; Mesa
    /// enters the mode anyway and takes a size-0 buffer for "not called").
    pub fn render_mode(&mut self, mode: RenderMode) -> GlResult<RenderModeResult> {
        self.outside_begin_end()?;
        let m = &mut self.modes;
        match mode {
            RenderMode::Select if m.select.size.is_none() => return Err(Error::InvalidOperation),
            RenderMode::Feedback if m.feedback.size.is_none() => {
                return Err(Error::InvalidOperation)
            }
            _ => {}
        }
        let (count, values) = match m.mode {
            RenderMode::Render => (0, ModeValues::None),
            RenderMode::Select => {
                let (n, values) = m.select.finish();
                let pointer = m.select.pointer;
                (n, ModeValues::Select { pointer, values })
            }
            RenderMode::Feedback => {
                let (n, values) = m.feedback.finish();
                let pointer = m.feedback.pointer;
                (n, ModeValues::Feedback { pointer, values })
            }
        };
        m.mode = mode;
        Ok(RenderModeResult { count, values })
    }

    /// The current glRenderMode.
    pub fn current_render_mode(&self) -> RenderMode {
        self.modes.mode
    }

    /// glSelectBuffer: `size` values at `pointer` (an address the core only
    /// reports back as GL_SELECTION_BUFFER_POINTER; the values come back from
    /// [`Context::render_mode`]). GL_INVALID_VALUE for a negative size,
    /// GL_INVALID_OPERATION in selection mode or inside glBegin/glEnd.
    pub fn select_buffer(&mut self, size: i32, pointer: usize) -> GlResult {
        self.outside_begin_end()?;
        if size < 0 {
            return Err(Error::InvalidValue);
        }
        if self.modes.mode == RenderMode::Select {
            return Err(Error::InvalidOperation);
        }
        self.modes.select.set_buffer(size as usize, pointer);
        Ok(())
    }

    /// glFeedbackBuffer: `size` values of `ty` vertices at `pointer` (see
    /// [`Context::select_buffer`]). GL_INVALID_OPERATION in feedback mode or
    /// inside glBegin/glEnd, GL_INVALID_VALUE for a negative size.
    pub fn feedback_buffer(&mut self, size: i32, ty: FeedbackType, pointer: usize) -> GlResult {
        self.outside_begin_end()?;
        if self.modes.mode == RenderMode::Feedback {
            return Err(Error::InvalidOperation);
        }
        if size < 0 {
            return Err(Error::InvalidValue);
        }
        self.modes.feedback.set_buffer(size as usize, ty, pointer);
        Ok(())
    }

    /// Name stack commands are ignored outside selection mode (§5.2) and
    /// illegal inside glBegin/glEnd.
    fn selecting(&self) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(self.modes.mode == RenderMode::Select)
    }

    /// glInitNames: empties the name stack.
    pub fn init_names(&mut self) -> GlResult {
        compile!(self, |c| c.init_names());
        if self.selecting()? {
            self.modes.select.init_names();
        }
        Ok(())
    }

    /// glLoadName: replaces the top name. GL_INVALID_OPERATION on an empty stack.
    pub fn load_name(&mut self, name: u32) -> GlResult {
        compile!(self, |c| c.load_name(name));
        if self.selecting()? {
            if self.modes.select.depth() == 0 {
                return Err(Error::InvalidOperation);
            }
            self.modes.select.load_name(name);
        }
        Ok(())
    }

    /// glPushName. GL_STACK_OVERFLOW on a full stack.
    pub fn push_name(&mut self, name: u32) -> GlResult {
        compile!(self, |c| c.push_name(name));
        if self.selecting()? {
            if self.modes.select.depth() >= MAX_NAME_STACK_DEPTH {
                return Err(Error::StackOverflow);
            }
            self.modes.select.push_name(name);
        }
        Ok(())
    }

    /// glPopName. GL_STACK_UNDERFLOW on an empty stack.
    pub fn pop_name(&mut self) -> GlResult {
        compile!(self, |c| c.pop_name());
        if self.selecting()? {
            if self.modes.select.depth() == 0 {
                return Err(Error::StackUnderflow);
            }
            self.modes.select.pop_name();
        }
        Ok(())
    }

    /// The name stack, bottom first (empty outside selection mode).
    pub fn name_stack(&self) -> &[u32] {
        self.modes.select.names()
    }

    /// glPassThrough: a marker in the feedback array; ignored in the other
    /// modes, illegal inside glBegin/glEnd.
    pub fn pass_through(&mut self, token: f32) -> GlResult {
        compile!(self, |c| c.pass_through(token));
        self.outside_begin_end()?;
        if self.modes.mode == RenderMode::Feedback {
            self.modes.feedback.token(GL_PASS_THROUGH_TOKEN as f32);
            self.modes.feedback.token(token);
        }
        Ok(())
    }

    /// The units whose texture coordinates a draw must carry for feedback:
    /// unit 0 in feedback mode (§5.3 returns only TEXTURE0's).
    pub(crate) fn feedback_units(&self) -> u8 {
        u8::from(self.modes.mode == RenderMode::Feedback)
    }

    /// glRasterPos/glWindowPos: in selection mode a valid raster position
    /// is a hit at its window z (§5.2).
    pub(crate) fn select_raster_pos_hit(&mut self, z: f32) {
        if self.modes.mode == RenderMode::Select {
            self.modes.select.hit(z);
        }
    }

    /// glBitmap, glDrawPixels and glCopyPixels: with a valid raster position, feedback mode writes
    /// `token` (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or GL_COPY_PIXEL_TOKEN)
    /// and the raster position as a vertex: window x y z, clip w, colour,
    /// texture coordinates of unit 0 (§5.3). Returns whether the command
    /// was consumed by feedback (or selection: nothing is drawn there).
    pub(crate) fn feedback_raster_item(
        &mut self,
        token: u32,
        win: [f32; 4],
        color: [f32; 4],
        tex: [f32; 4],
    ) -> bool {
        match self.modes.mode {
            RenderMode::Render => false,
            RenderMode::Select => true,
            RenderMode::Feedback => {
                self.modes.feedback.token(token as f32);
                self.modes.feedback.vertex(win, &color, &tex);
                true
            }
        }
    }

    /// glGetPointerv for the selection and feedback arrays; None for other
    /// pnames (GL_SELECTION_BUFFER_POINTER, GL_FEEDBACK_BUFFER_POINTER).
    pub fn render_mode_pointer(&self, pname: u32) -> Option<usize> {
        match pname {
            GL_SELECTION_BUFFER_POINTER => Some(self.modes.select.pointer),
            GL_FEEDBACK_BUFFER_POINTER => Some(self.modes.feedback.pointer),
            _ => None,
        }
    }

    /// glGet of the §6.2 selection and feedback state (tables 6.31, 6.32).
    pub(crate) fn render_mode_get(&self, pname: u32) -> Option<(crate::GetKind, Vec<f64>)> {
        use crate::GetKind::*;
        let m = &self.modes;
        Some(match pname {
            GL_RENDER_MODE => (Enum, vec![m.mode.gl() as f64]),
            GL_NAME_STACK_DEPTH => (Int, vec![m.select.depth() as f64]),
            GL_MAX_NAME_STACK_DEPTH => (Int, vec![MAX_NAME_STACK_DEPTH as f64]),
            GL_SELECTION_BUFFER_SIZE => (Int, vec![m.select.size.unwrap_or(0) as f64]),
            GL_FEEDBACK_BUFFER_SIZE => (Int, vec![m.feedback.size.unwrap_or(0) as f64]),
            GL_FEEDBACK_BUFFER_TYPE => (Enum, vec![m.feedback.ty.gl() as f64]),
            _ => return None,
        })
    }
}
