//! The README feature table: which entry points the C library implements,
//! derived from the same scan that decides what goes into missing.rs, so
//! the table cannot claim more than the library does.

use std::collections::BTreeSet;
use std::fmt::Write;

use crate::{Api, OSMESA_FUNCTIONS};

pub const BEGIN: &str = "<!-- feature-table:begin -->";
pub const END: &str = "<!-- feature-table:end -->";

/// Type suffixes in the order the GL man pages list them.
const TYPE_SUFFIXES: [&str; 8] = ["b", "s", "i", "f", "d", "ub", "us", "ui"];

/// A name split as `base` + dimension + type suffix + `v`
/// (`glVertex3fv` = `glVertex` `3` `f` `v`), or `base` + `{1,2,3}D`
/// (`glTexImage2D`).
#[derive(Debug, PartialEq, Eq)]
struct Split {
    base: String,
    dim: Option<char>,
    ty: Option<&'static str>,
    v: bool,
    /// `D` of `glTexImage2D`: the dimension is followed by it.
    d_suffix: bool,
}

fn split(name: &str) -> Split {
    let b = name.as_bytes();
    let n = b.len();
    if n > 2 && b[n - 1] == b'D' && (b'1'..=b'3').contains(&b[n - 2]) {
        return Split {
            base: name[..n - 2].to_string(),
            dim: Some(b[n - 2] as char),
            ty: None,
            v: false,
            d_suffix: true,
        };
    }
    let mut rest = name;
    let v = rest.ends_with('v');
    if v {
        rest = &rest[..rest.len() - 1];
    }
    // Longest suffix first: `ub` before `b`.
    let mut ty = None;
    for t in ["ub", "us", "ui", "b", "s", "i", "f", "d"] {
        if let Some(r) = rest.strip_suffix(t) {
            ty = Some(TYPE_SUFFIXES.iter().copied().find(|x| *x == t).unwrap());
            rest = r;
            break;
        }
    }
    let mut dim = None;
    if let Some(c) = rest.chars().last().filter(|c| ('1'..='4').contains(c)) {
        dim = Some(c);
        rest = &rest[..rest.len() - 1];
    }
    Split {
        base: rest.to_string(),
        dim,
        ty,
        v,
        d_suffix: false,
    }
}

/// `{a,b}` for several choices, `a` for one.
fn choice(items: &[String]) -> String {
    match items.len() {
        0 => String::new(),
        1 => items[0].clone(),
        _ => format!("{{{}}}", items.join(",")),
    }
}

/// Groups names into families (`glVertex{2,3,4}{s,i,f,d}[v]`). A split is
/// only trusted when at least two names share the base: `glEnd` is not a
/// `d` variant of `glEn`.
fn families(names: &[&str]) -> Vec<(String, Vec<String>)> {
    let mut groups: Vec<(String, Vec<&str>)> = Vec::new();
    for &n in names {
        let base = split(n).base;
        match groups.iter_mut().find(|g| g.0 == base) {
            Some(g) => g.1.push(n),
            None => groups.push((base, vec![n])),
        }
    }
    let mut out = Vec::new();
    for (base, members) in groups {
        if members.len() == 1 {
            out.push((members[0].to_string(), vec![members[0].to_string()]));
            continue;
        }
        let splits: Vec<Split> = members.iter().map(|m| split(m)).collect();
        let mut dims: Vec<String> = splits
            .iter()
            .filter_map(|s| s.dim)
            .map(String::from)
            .collect();
        dims.sort();
        dims.dedup();
        let tys: Vec<String> = TYPE_SUFFIXES
            .iter()
            .filter(|t| splits.iter().any(|s| s.ty == Some(**t)))
            .map(|t| t.to_string())
            .collect();
        let typed = splits.iter().filter(|s| s.ty.is_some()).count();
        let ty_part = if typed > 0 && typed < splits.len() {
            // Some members have no type suffix (glEdgeFlag / glEdgeFlagv).
            format!("[{}]", choice(&tys))
        } else {
            choice(&tys)
        };
        let vs = splits.iter().filter(|s| s.v).count();
        let v_part = match vs {
            0 => "",
            x if x == splits.len() => "v",
            _ => "[v]",
        };
        let d = if splits.iter().any(|s| s.d_suffix) {
            "D"
        } else {
            ""
        };
        let label = format!("{base}{}{d}{ty_part}{v_part}", choice(&dims));
        out.push((label, members.iter().map(|m| m.to_string()).collect()));
    }
    out
}

fn table(s: &mut String, names: &[&str], implemented: &BTreeSet<String>) {
    s.push_str("| Functions | Status |\n|---|---|\n");
    for (label, members) in families(names) {
        let missing: Vec<&String> = members
            .iter()
            .filter(|m| !implemented.contains(*m))
            .collect();
        let status = if missing.is_empty() {
            "implemented".to_string()
        } else if missing.len() == members.len() {
            "missing".to_string()
        } else {
            let list: Vec<String> = missing.iter().map(|m| format!("`{m}`")).collect();
            format!(
                "partial ({} of {}; missing {})",
                members.len() - missing.len(),
                members.len(),
                list.join(", ")
            )
        };
        let _ = writeln!(s, "| `{label}` | {status} |");
    }
}

/// The text that goes between the markers.
fn content(api: &Api, implemented: &BTreeSet<String>) -> String {
    let mut s = String::new();
    s.push_str("<!-- Generated by tools/glgen (cargo run -p glgen) from the extern \"C\" functions in capi/src; do not edit. -->\n");
    let total = api.all_commands().count();
    let done = api
        .all_commands()
        .filter(|c| implemented.contains(&c.proto.name))
        .count();
    let _ = writeln!(s, "\n{done} of {total} entry points implemented.");
    for sec in &api.sections {
        let names: Vec<&str> = sec.commands.iter().map(|c| c.proto.name.as_str()).collect();
        let n_done = names.iter().filter(|n| implemented.contains(**n)).count();
        let _ = writeln!(s, "\n### {} ({n_done} of {})\n", sec.title, names.len());
        table(&mut s, &names, implemented);
    }
    let os_done = OSMESA_FUNCTIONS
        .iter()
        .filter(|n| implemented.contains(**n))
        .count();
    let _ = writeln!(
        s,
        "\n### OSMesa ({os_done} of {})\n",
        OSMESA_FUNCTIONS.len()
    );
    s.push_str("| Functions | Status |\n|---|---|\n");
    // One row each: the OSMesa names do not form suffix families.
    for n in OSMESA_FUNCTIONS {
        let st = if implemented.contains(n) {
            "implemented"
        } else {
            "missing"
        };
        let _ = writeln!(s, "| `{n}` | {st} |");
    }
    s
}

/// README.md with the text between the markers replaced (the rest is kept
/// byte for byte); a README without markers is not touched beyond adding
/// them, and a missing one becomes `# softgl` plus the table.
pub fn update(old: Option<&str>, api: &Api, implemented: &BTreeSet<String>) -> String {
    let table = content(api, implemented);
    let old = old.unwrap_or("# softgl\n");
    match (old.find(BEGIN), old.find(END)) {
        (Some(b), Some(e)) if b < e => {
            let head = &old[..b + BEGIN.len()];
            let tail = &old[e..];
            format!("{head}\n{table}{tail}")
        }
        _ => {
            let sep = if old.ends_with('\n') { "\n" } else { "\n\n" };
            format!("{old}{sep}{BEGIN}\n{table}{END}\n")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(names: &[&str]) -> Vec<String> {
        families(names).into_iter().map(|f| f.0).collect()
    }

    #[test]
    fn vertex_family() {
        let mut names = Vec::new();
        for d in ["2", "3", "4"] {
            for t in ["d", "f", "i", "s"] {
                names.push(format!("glVertex{d}{t}"));
                names.push(format!("glVertex{d}{t}v"));
            }
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        assert_eq!(labels(&refs), vec!["glVertex{2,3,4}{s,i,f,d}[v]"]);
    }

    #[test]
    fn lone_names_stay_whole() {
        assert_eq!(
            labels(&["glEnd", "glIsEnabled", "glGetFloatv"]),
            vec!["glEnd", "glIsEnabled", "glGetFloatv"]
        );
    }

    #[test]
    fn odd_families() {
        assert_eq!(
            labels(&["glEdgeFlag", "glEdgeFlagv"]),
            vec!["glEdgeFlag[v]"]
        );
        assert_eq!(
            labels(&["glTexImage1D", "glTexImage2D", "glTexImage3D"]),
            vec!["glTexImage{1,2,3}D"]
        );
        assert_eq!(
            labels(&["glGetQueryObjectiv", "glGetQueryObjectuiv"]),
            vec!["glGetQueryObject{i,ui}v"]
        );
        assert_eq!(labels(&["glScaled", "glScalef"]), vec!["glScale{f,d}"]);
    }

    #[test]
    fn markers_keep_the_rest() {
        let old =
            "# x\nintro\n<!-- feature-table:begin -->\nold\n<!-- feature-table:end -->\nafter\n";
        let api = Api {
            sections: Vec::new(),
        };
        let new = update(Some(old), &api, &BTreeSet::new());
        assert!(new.starts_with("# x\nintro\n<!-- feature-table:begin -->\n"));
        assert!(new.ends_with("<!-- feature-table:end -->\nafter\n"));
        assert!(!new.contains("\nold\n"));
    }
}
