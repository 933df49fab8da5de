//! GL errors (GL 1.5 §2.5). The Rust API returns them as `Err`; the C ABI
//! turns them into the sticky flag that `glGetError` reports.

use crate::gl::*;

/// A GL error. Each maps to one `GL_*` error code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Error {
    /// GL_INVALID_ENUM: an enum argument out of range.
    InvalidEnum,
    /// GL_INVALID_VALUE: a numeric argument out of range.
    InvalidValue,
    /// GL_INVALID_OPERATION: the operation is illegal in the current state
    /// (also: an entry point softgl does not implement yet).
    InvalidOperation,
    /// GL_STACK_OVERFLOW.
    StackOverflow,
    /// GL_STACK_UNDERFLOW.
    StackUnderflow,
    /// GL_OUT_OF_MEMORY: an allocation for a user-sized request failed.
    OutOfMemory,
}

impl Error {
    /// The GL error code (`GL_INVALID_ENUM` …).
    pub fn code(self) -> u32 {
        match self {
            Error::InvalidEnum => GL_INVALID_ENUM,
            Error::InvalidValue => GL_INVALID_VALUE,
            Error::InvalidOperation => GL_INVALID_OPERATION,
            Error::StackOverflow => GL_STACK_OVERFLOW,
            Error::StackUnderflow => GL_STACK_UNDERFLOW,
            Error::OutOfMemory => GL_OUT_OF_MEMORY,
        }
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            Error::InvalidEnum => "GL_INVALID_ENUM",
            Error::InvalidValue => "GL_INVALID_VALUE",
            Error::InvalidOperation => "GL_INVALID_OPERATION",
            Error::StackOverflow => "GL_STACK_OVERFLOW",
            Error::StackUnderflow => "GL_STACK_UNDERFLOW",
            Error::OutOfMemory => "GL_OUT_OF_MEMORY",
        };
        f.write_str(s)
    }
}

impl std::error::Error for Error {}

/// Result of a GL command.
pub type GlResult<T = ()> = Result<T, Error>;
