//! Matrix stacks (GL 1.5 §2.11.2): glMatrixMode, glLoad/Mult[Transpose]Matrix,
//! glPush/PopMatrix, glTranslate/Rotate/Scale, glFrustum, glOrtho.

use crate::context::Context;
use crate::dlist::compile;
use crate::enums::MatrixMode;
use crate::error::{Error, GlResult};
use crate::math::Mat4;
use crate::state::MatrixStack;

impl Context {
    fn stack_mut(&mut self) -> &mut MatrixStack {
        let unit = self.st.texture.active;
        let t = &mut self.st.transform;
        match t.mode {
            MatrixMode::Modelview => &mut t.modelview,
            MatrixMode::Projection => &mut t.projection,
            MatrixMode::Texture => &mut t.texture[unit],
        }
    }

    fn set_top(&mut self, m: Mat4) -> GlResult {
        self.outside_begin_end()?;
        *self.stack_mut().top_mut() = m;
        Ok(())
    }

    fn mult_top(&mut self, m: &Mat4) -> GlResult {
        self.outside_begin_end()?;
        let top = self.stack_mut().top_mut();
        *top = top.mul(m);
        Ok(())
    }

    /// glMatrixMode.
    pub fn matrix_mode(&mut self, mode: MatrixMode) -> GlResult {
        compile!(self, |c| c.matrix_mode(mode));
        self.outside_begin_end()?;
        self.st.transform.mode = mode;
        Ok(())
    }

    /// The matrix mode in effect.
    pub fn current_matrix_mode(&self) -> MatrixMode {
        self.st.transform.mode
    }

    /// glLoadIdentity.
    pub fn load_identity(&mut self) -> GlResult {
        compile!(self, |c| c.load_identity());
        self.set_top(Mat4::IDENTITY)
    }

    /// glLoadMatrixf (column-major).
    pub fn load_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.load_matrix(&m));
        self.set_top(Mat4(*m))
    }

    /// glLoadMatrixd: doubles are converted to float, as Mesa stores them.
    pub fn load_matrix_d(&mut self, m: &[f64; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.load_matrix_d(&m));
        self.set_top(Mat4(m.map(|v| v as f32)))
    }

    /// glMultMatrixf.
    pub fn mult_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.mult_matrix(&m));
        self.mult_top(&Mat4(*m))
    }

    /// glMultMatrixd.
    pub fn mult_matrix_d(&mut self, m: &[f64; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.mult_matrix_d(&m));
        self.mult_top(&Mat4(m.map(|v| v as f32)))
    }

    /// glLoadTransposeMatrixf (GL 1.3, row-major input).
    pub fn load_transpose_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.load_transpose_matrix(&m));
        self.set_top(Mat4(*m).transpose())
    }

    /// glLoadTransposeMatrixd.
    pub fn load_transpose_matrix_d(&mut self, m: &[f64; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.load_transpose_matrix_d(&m));
        self.set_top(Mat4(m.map(|v| v as f32)).transpose())
    }

    /// glMultTransposeMatrixf.
    pub fn mult_transpose_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.mult_transpose_matrix(&m));
        self.mult_top(&Mat4(*m).transpose())
    }

    /// glMultTransposeMatrixd.
    pub fn mult_transpose_matrix_d(&mut self, m: &[f64; 16]) -> GlResult {
        compile!(self, [m = *m], |c| c.mult_transpose_matrix_d(&m));
        self.mult_top(&Mat4(m.map(|v| v as f32)).transpose())
    }

    /// glPushMatrix: GL_STACK_OVERFLOW when the stack is full.
    pub fn push_matrix(&mut self) -> GlResult {
        compile!(self, |c| c.push_matrix());
        self.outside_begin_end()?;
        let s = self.stack_mut();
        if s.stack.len() >= s.max {
            return Err(Error::StackOverflow);
        }
        let top = *s.top();
        s.stack.push(top);
        Ok(())
    }

    /// glPopMatrix: GL_STACK_UNDERFLOW with one matrix left.
    pub fn pop_matrix(&mut self) -> GlResult {
        compile!(self, |c| c.pop_matrix());
        self.outside_begin_end()?;
        let s = self.stack_mut();
        if s.stack.len() <= 1 {
            return Err(Error::StackUnderflow);
        }
        s.stack.pop();
        Ok(())
    }

    /// glTranslatef.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        compile!(self, |c| c.translate(x, y, z));
        self.outside_begin_end()?;
        let top = self.stack_mut().top_mut();
        *top = top.translate(x, y, z);
        Ok(())
    }

    /// glRotatef (degrees, about the axis (x, y, z)).
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) -> GlResult {
        compile!(self, |c| c.rotate(angle, x, y, z));
        self.mult_top(&Mat4::rotation(angle, x, y, z))
    }

    /// glScalef.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        compile!(self, |c| c.scale(x, y, z));
        self.outside_begin_end()?;
        let top = self.stack_mut().top_mut();
        *top = top.scale(x, y, z);
        Ok(())
    }

    /// glFrustum: GL_INVALID_VALUE if near or far ≤ 0, left = right,
    /// bottom = top or near = far.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        compile!(self, |c| c.frustum(l, r, b, t, n, f));
        self.outside_begin_end()?;
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return Err(Error::InvalidValue);
        }
        self.mult_top(&Mat4::frustum(
            l as f32, r as f32, b as f32, t as f32, n as f32, f as f32,
        ))
    }

    /// glOrtho: GL_INVALID_VALUE if left = right, bottom = top or near = far.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        compile!(self, |c| c.ortho(l, r, b, t, n, f));
        self.outside_begin_end()?;
        if l == r || b == t || n == f {
            return Err(Error::InvalidValue);
        }
        self.mult_top(&Mat4::ortho(
            l as f32, r as f32, b as f32, t as f32, n as f32, f as f32,
        ))
    }

    /// The top of the stack `mode` selects (the active unit's for GL_TEXTURE).
    pub fn matrix(&self, mode: MatrixMode) -> [f32; 16] {
        let t = &self.st.transform;
        match mode {
            MatrixMode::Modelview => t.modelview.top().0,
            MatrixMode::Projection => t.projection.top().0,
            MatrixMode::Texture => t.texture[self.st.texture.active].top().0,
        }
    }
}
