//! A small reader for the parts of the Khronos `gl.xml` that glgen needs:
//! `<enum>` definitions, `<command>` prototypes, and the `<require>` lists of
//! `<feature>`s and `<extension>`s.
//!
//! gl.xml is machine-generated and very regular (one tag per line for enums,
//! `<proto>`/`<param>` on one line each), so a tag scanner is enough and keeps
//! glgen free of dependencies. Anything unexpected panics with context rather
//! than being skipped, so a registry update cannot silently drop tokens.

use std::collections::HashMap;

/// One `<enum value=".." name=".."/>` definition.
#[derive(Clone, Debug)]
pub struct EnumDef {
    pub name: String,
    /// The value text exactly as gl.xml spells it (`0x0004`, `1`, ...).
    pub value: String,
    /// gl.xml's `type` attribute: `u` (unsigned int) or `ull` (uint64).
    pub ty: Option<String>,
}

/// One `<param>` of a command, or the return part of its `<proto>`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CDecl {
    /// The C type text with tags removed, e.g. `const GLubyte *`.
    pub ctype: String,
    pub name: String,
}

#[derive(Clone, Debug)]
pub struct Command {
    /// Return type and the command's name.
    pub proto: CDecl,
    pub params: Vec<CDecl>,
}

/// The names a `<feature>` or `<extension>` requires (removes are ignored:
/// no GL 1.x feature has any, and deprecation only applies to core profiles).
#[derive(Clone, Debug, Default)]
pub struct Requires {
    pub enums: Vec<String>,
    pub commands: Vec<String>,
}

pub struct Registry {
    pub enums: HashMap<String, EnumDef>,
    pub commands: HashMap<String, Command>,
    /// Keyed by feature `number` for `api="gl"` (e.g. `1.3`).
    pub features: HashMap<String, Requires>,
    /// Keyed by extension name (e.g. `GL_ARB_imaging`).
    pub extensions: HashMap<String, Requires>,
}

/// Removes `<!-- ... -->` comments: gl.xml keeps retired enums in comments,
/// and those must not become definitions.
fn strip_comments(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut rest = s;
    while let Some(i) = rest.find("<!--") {
        out.push_str(&rest[..i]);
        let j = rest[i..].find("-->").expect("unterminated XML comment") + i + 3;
        rest = &rest[j..];
    }
    out.push_str(rest);
    out
}

/// The value of attribute `name` in a start tag's text (`<enum a="b" ...>`).
pub fn attr(tag: &str, name: &str) -> Option<String> {
    let pat = format!(" {name}=\"");
    let i = tag.find(&pat)? + pat.len();
    let j = tag[i..].find('"')? + i;
    Some(unescape(&tag[i..j]))
}

fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// All start tags `<tag ...>` / `<tag .../>` of element `tag` in `s`.
fn start_tags<'a>(s: &'a str, tag: &str) -> Vec<&'a str> {
    let open = format!("<{tag}");
    let mut out = Vec::new();
    let mut pos = 0;
    while let Some(i) = s[pos..].find(&open) {
        let i = pos + i;
        let after = s.as_bytes().get(i + open.len()).copied();
        // `<enum` must not match `<enums`.
        if matches!(after, Some(b' ' | b'>' | b'/' | b'\n' | b'\t')) {
            let j = s[i..].find('>').expect("unterminated tag") + i + 1;
            out.push(&s[i..j]);
            pos = j;
        } else {
            pos = i + open.len();
        }
    }
    out
}

/// All elements `<tag ...>body</tag>` in `s` as (start tag, body); does not
/// handle nesting of the same element, which gl.xml never does.
fn elements<'a>(s: &'a str, tag: &str) -> Vec<(&'a str, &'a str)> {
    let close = format!("</{tag}>");
    let mut out = Vec::new();
    let mut pos = 0;
    for st in start_tags(s, tag) {
        let i = s[pos..].find(st).expect("tag vanished") + pos;
        let body_start = i + st.len();
        if st.ends_with("/>") {
            out.push((st, ""));
            pos = body_start;
            continue;
        }
        let j = s[body_start..]
            .find(&close)
            .unwrap_or_else(|| panic!("no {close} after {st}"))
            + body_start;
        out.push((st, &s[body_start..j]));
        pos = j + close.len();
    }
    out
}

/// Text content with all tags removed and whitespace collapsed.
fn text(s: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in s.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            _ if !in_tag => out.push(c),
            _ => {}
        }
    }
    unescape(&out)
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Splits `<proto>`/`<param>` content into the C type and the name.
fn decl(body: &str) -> CDecl {
    let (_, name_body) = elements(body, "name")
        .into_iter()
        .next()
        .unwrap_or_else(|| panic!("no <name> in {body}"));
    let name_at = body.find("<name>").unwrap();
    CDecl {
        ctype: text(&body[..name_at]),
        name: text(name_body),
    }
}

fn requires(body: &str) -> Requires {
    let mut r = Requires::default();
    for (tag, inner) in elements(body, "require") {
        // Only the GL compatibility API matters (GL 1.x is all compatibility);
        // `api="gles2"` or core-only lists are for other APIs.
        if let Some(api) = attr(tag, "api") {
            if api != "gl" {
                continue;
            }
        }
        if let Some(p) = attr(tag, "profile") {
            if p != "compatibility" {
                continue;
            }
        }
        for t in start_tags(inner, "enum") {
            r.enums
                .push(attr(t, "name").expect("require enum without name"));
        }
        for t in start_tags(inner, "command") {
            r.commands
                .push(attr(t, "name").expect("require command without name"));
        }
    }
    r
}

impl Registry {
    pub fn parse(xml: &str) -> Registry {
        let xml = strip_comments(xml);

        let mut enums = HashMap::new();
        for (_, block) in elements(&xml, "enums") {
            for t in start_tags(block, "enum") {
                let name = attr(t, "name").expect("enum without name");
                let value = attr(t, "value").unwrap_or_else(|| panic!("enum {name} without value"));
                // Some names have per-API definitions; the plain and `gl` ones
                // are ours, a `gles*`-only one must not override them.
                match attr(t, "api").as_deref() {
                    None | Some("gl") => {}
                    Some(_) => continue,
                }
                let ty = attr(t, "type");
                enums.insert(name.clone(), EnumDef { name, value, ty });
            }
        }

        let mut commands = HashMap::new();
        let (_, cmds) = elements(&xml, "commands")
            .into_iter()
            .next()
            .expect("no <commands>");
        for (_, body) in elements(cmds, "command") {
            let (_, proto) = elements(body, "proto")
                .into_iter()
                .next()
                .expect("command without proto");
            let proto = decl(proto);
            let params = elements(body, "param")
                .into_iter()
                .map(|(_, p)| decl(p))
                .collect();
            commands.insert(proto.name.clone(), Command { proto, params });
        }

        let mut features = HashMap::new();
        for (tag, body) in elements(&xml, "feature") {
            if attr(tag, "api").as_deref() == Some("gl") {
                let n = attr(tag, "number").expect("feature without number");
                features.insert(n, requires(body));
            }
        }

        let mut extensions = HashMap::new();
        for (tag, body) in elements(&xml, "extension") {
            let n = attr(tag, "name").expect("extension without name");
            extensions.insert(n, requires(body));
        }

        Registry {
            enums,
            commands,
            features,
            extensions,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decl_splits_type_and_name() {
        let d = decl("const <ptype>GLubyte</ptype> *<name>glGetString</name>");
        assert_eq!(d.ctype, "const GLubyte *");
        assert_eq!(d.name, "glGetString");
    }

    #[test]
    fn enum_does_not_match_enums() {
        let s = r#"<enums a="1"><enum value="1" name="X"/></enums>"#;
        assert_eq!(start_tags(s, "enum").len(), 1);
    }
}
