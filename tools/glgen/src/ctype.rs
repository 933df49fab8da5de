//! The GL C types, and the mapping of gl.xml's C declarations to Rust.

/// `(name, C definition, Rust definition)` for every GL type softgl uses.
/// The C side follows Mesa's gl.h (plain C types, no khrplatform.h) so the
/// header is self-contained; the Rust side has the same sizes and
/// signedness, which is all the C ABI needs.
pub const TYPES: [(&str, &str, &str); 18] = [
    ("GLenum", "unsigned int", "u32"),
    ("GLboolean", "unsigned char", "u8"),
    ("GLbitfield", "unsigned int", "u32"),
    ("GLvoid", "void", "core::ffi::c_void"),
    ("GLbyte", "signed char", "i8"),
    ("GLubyte", "unsigned char", "u8"),
    ("GLshort", "short", "i16"),
    ("GLushort", "unsigned short", "u16"),
    ("GLint", "int", "i32"),
    ("GLuint", "unsigned int", "u32"),
    ("GLsizei", "int", "i32"),
    ("GLfloat", "float", "f32"),
    ("GLclampf", "float", "f32"),
    ("GLdouble", "double", "f64"),
    ("GLclampd", "double", "f64"),
    ("GLintptr", "ptrdiff_t", "isize"),
    ("GLsizeiptr", "ptrdiff_t", "isize"),
    ("GLchar", "char", "i8"),
];

/// A parsed C type: base type name, whether the base is const, and for
/// each `*` (innermost first) whether the pointer itself is const.
#[derive(Debug, PartialEq, Eq)]
pub struct CType {
    pub base: String,
    pub base_const: bool,
    pub ptrs: Vec<bool>,
}

impl CType {
    pub fn parse(s: &str) -> CType {
        let spaced = s.replace('*', " * ");
        let mut base = None;
        let mut base_const = false;
        let mut ptrs: Vec<bool> = Vec::new();
        for tok in spaced.split_whitespace() {
            match tok {
                "*" => ptrs.push(false),
                "const" => match ptrs.last_mut() {
                    Some(p) => *p = true,
                    None => base_const = true,
                },
                t => {
                    assert!(base.is_none(), "two base types in C type {s:?}");
                    base = Some(t.to_string());
                }
            }
        }
        CType {
            base: base.unwrap_or_else(|| panic!("no base type in {s:?}")),
            base_const,
            ptrs,
        }
    }

    pub fn is_void(&self) -> bool {
        self.base == "void" && self.ptrs.is_empty()
    }

    /// The GL type name the Rust side needs (`void` is `GLvoid`).
    pub fn rust_base(&self) -> String {
        let b = if self.base == "void" {
            "GLvoid"
        } else {
            &self.base
        };
        assert!(
            TYPES.iter().any(|t| t.0 == b),
            "C type {b} has no Rust mapping"
        );
        b.to_string()
    }

    /// The Rust spelling, e.g. `*const *const GLvoid` for `const void *const*`.
    pub fn rust(&self) -> String {
        let mut t = self.rust_base();
        // The pointee of the first `*` is the base; of each later one, the
        // previous pointer.
        let mut pointee_const = self.base_const;
        for &p in &self.ptrs {
            t = format!("*{} {t}", if pointee_const { "const" } else { "mut" });
            pointee_const = p;
        }
        t
    }

    /// A Rust expression of this type that means "nothing": what a stub
    /// returns (0, 0.0, GL_FALSE, NULL).
    pub fn rust_zero(&self) -> &'static str {
        if !self.ptrs.is_empty() {
            // `*const` or `*mut` is decided by the outermost pointee.
            let n = self.ptrs.len();
            let outer_pointee_const = if n == 1 {
                self.base_const
            } else {
                self.ptrs[n - 2]
            };
            return if outer_pointee_const {
                "core::ptr::null()"
            } else {
                "core::ptr::null_mut()"
            };
        }
        match self.base.as_str() {
            "GLfloat" | "GLclampf" | "GLdouble" | "GLclampd" => "0.0",
            _ => "0",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pointers() {
        assert_eq!(
            CType::parse("const void *const*").rust(),
            "*const *const GLvoid"
        );
        assert_eq!(CType::parse("const GLubyte *").rust(), "*const GLubyte");
        assert_eq!(CType::parse("void **").rust(), "*mut *mut GLvoid");
        assert_eq!(CType::parse("GLfloat *").rust(), "*mut GLfloat");
        assert_eq!(CType::parse("GLenum").rust(), "GLenum");
        assert!(CType::parse("void").is_void());
    }

    #[test]
    fn zeros() {
        assert_eq!(
            CType::parse("const GLubyte *").rust_zero(),
            "core::ptr::null()"
        );
        assert_eq!(CType::parse("void *").rust_zero(), "core::ptr::null_mut()");
        assert_eq!(CType::parse("GLboolean").rust_zero(), "0");
        assert_eq!(CType::parse("GLfloat").rust_zero(), "0.0");
    }
}
