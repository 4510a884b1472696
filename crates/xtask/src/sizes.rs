//! `cargo xtask web --sizes`: what the web module is made of, by section, by crate and by function.
//!
//! Function names come from the module's `name` section when it has one, or from the symbol map
//! the web build writes beside a stripped module (`stepwise_app_bg.symbols`, one `index name` line
//! per function), so the report works on the shipped file too.

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context as _, bail};

/// One top-level section of the module.
struct Section {
    /// Its name: the standard name, or `custom "<name>"`.
    name: String,
    /// Its payload bytes.
    bytes: usize,
    /// Its payload's gzip -9 size on its own.
    gzip: u64,
}

/// The section names of the wasm binary format, by id.
fn section_name(id: u8) -> &'static str {
    match id {
        1 => "type",
        2 => "import",
        3 => "function",
        4 => "table",
        5 => "memory",
        6 => "global",
        7 => "export",
        8 => "start",
        9 => "element",
        10 => "code",
        11 => "data",
        12 => "data count",
        13 => "tag",
        _ => "unknown",
    }
}

/// Reads an unsigned LEB128 number at `*at`, advancing it.
fn leb128(bytes: &[u8], at: &mut usize) -> anyhow::Result<usize> {
    let mut value: usize = 0;
    let mut shift = 0;
    loop {
        let &byte = bytes.get(*at).context("truncated wasm (LEB128)")?;
        *at += 1;
        value |= usize::from(byte & 0x7f) << shift;
        if byte & 0x80 == 0 {
            return Ok(value);
        }
        shift += 7;
        if shift > 35 {
            bail!("malformed wasm (LEB128 too long)");
        }
    }
}

/// Each top-level section's id, custom-section name (empty for standard sections) and byte range
/// (header included), in file order.
fn section_spans(bytes: &[u8]) -> anyhow::Result<Vec<(u8, String, std::ops::Range<usize>)>> {
    if bytes.get(..4) != Some(b"\0asm") {
        bail!("not a wasm module");
    }
    let mut at = 8;
    let mut spans = Vec::new();
    while at < bytes.len() {
        let start = at;
        let id = bytes[at];
        at += 1;
        let len = leb128(bytes, &mut at)?;
        let payload = bytes.get(at..at + len).context("truncated wasm section")?;
        let name = if id == 0 {
            let mut name_at = 0;
            let name_len = leb128(payload, &mut name_at)?;
            let name = payload
                .get(name_at..name_at + name_len)
                .context("truncated custom section name")?;
            String::from_utf8_lossy(name).into_owned()
        } else {
            String::new()
        };
        at += len;
        spans.push((id, name, start..at));
    }
    Ok(spans)
}

/// The module without the custom sections named in `dropped` (function indices are unchanged,
/// so a symbol map written before still reads the stripped module's stack traces).
pub fn without_custom_sections(bytes: &[u8], dropped: &[&str]) -> anyhow::Result<Vec<u8>> {
    let mut kept = bytes.get(..8).context("not a wasm module")?.to_vec();
    for (id, name, range) in section_spans(bytes)? {
        if !(id == 0 && dropped.contains(&name.as_str())) {
            kept.extend_from_slice(&bytes[range]);
        }
    }
    Ok(kept)
}

/// The module's top-level sections in file order.
fn sections(bytes: &[u8]) -> anyhow::Result<Vec<Section>> {
    let mut found = Vec::new();
    for (id, name, range) in section_spans(bytes)? {
        let mut payload_at = range.start + 1;
        leb128(bytes, &mut payload_at)?;
        found.push(Section {
            name: if id == 0 {
                format!("custom \"{name}\"")
            } else {
                section_name(id).to_owned()
            },
            bytes: range.end - payload_at,
            gzip: crate::web::gzip_len(&bytes[payload_at..range.end])?,
        });
    }
    Ok(found)
}

/// Body sizes by function index (imports first, as `None`) and the `name` section's names.
type Functions = (Vec<Option<usize>>, HashMap<u32, String>);

/// Each defined function's body size, indexed by function index (imports first, as `None`).
fn function_bodies(bytes: &[u8]) -> anyhow::Result<Functions> {
    let mut sizes = Vec::new();
    let mut names = HashMap::new();
    for payload in wasmparser::Parser::new(0).parse_all(bytes) {
        match payload.context("parsing the wasm module")? {
            wasmparser::Payload::ImportSection(imports) => {
                for import in imports.into_imports() {
                    if matches!(
                        import.context("reading an import")?.ty,
                        wasmparser::TypeRef::Func(_) | wasmparser::TypeRef::FuncExact(_)
                    ) {
                        sizes.push(None);
                    }
                }
            }
            wasmparser::Payload::CodeSectionEntry(body) => sizes.push(Some(body.range().len())),
            wasmparser::Payload::CustomSection(custom) => {
                if let wasmparser::KnownCustom::Name(reader) = custom.as_known() {
                    for subsection in reader {
                        if let Ok(wasmparser::Name::Function(map)) = subsection {
                            for naming in map.into_iter().flatten() {
                                names.insert(naming.index, naming.name.to_owned());
                            }
                        }
                    }
                }
            }
            _ => {}
        }
    }
    Ok((sizes, names))
}

/// Reads a symbol map written by [`write_symbol_map`].
fn read_symbol_map(path: &Path) -> anyhow::Result<HashMap<u32, String>> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    Ok(text
        .lines()
        .filter_map(|line| {
            let (index, name) = line.split_once(' ')?;
            Some((index.parse().ok()?, name.to_owned()))
        })
        .collect())
}

/// Writes the module's function names as `index name` lines, so a crash's `wasm-function[i]`
/// frames can be read after the `name` section is stripped. Returns how many names it wrote.
pub fn write_symbol_map(module: &[u8], path: &Path) -> anyhow::Result<usize> {
    let (_, names) = function_bodies(module)?;
    let mut indices: Vec<&u32> = names.keys().collect();
    indices.sort_unstable();
    let mut text = String::new();
    for index in &indices {
        let name = rustc_demangle::demangle(&names[index]).to_string();
        let _ = writeln!(text, "{index} {name:#}");
    }
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))?;
    Ok(indices.len())
}

/// The crate a demangled function name belongs to: its first path segment, looking through
/// `<T as Trait>` and `<impl ...>` wrappers at the type's crate.
fn crate_of(name: &str) -> String {
    let trimmed = name.trim_start_matches(['<', '&', '*', ' ']);
    let trimmed = trimmed.strip_prefix("mut ").unwrap_or(trimmed);
    let trimmed = trimmed.strip_prefix("dyn ").unwrap_or(trimmed);
    let end = trimmed
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(trimmed.len());
    match &trimmed[..end] {
        "" => "(unnamed)".to_owned(),
        krate => krate.to_owned(),
    }
}

/// Prints the report for the module at `path`, with `top` largest functions.
pub fn report(path: &Path, top: usize) -> anyhow::Result<()> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let total_gzip = crate::web::gzip_len(&bytes)?;
    println!(
        "{}: {} bytes raw, {} bytes gzip -9",
        path.display(),
        bytes.len(),
        total_gzip
    );
    println!("\nsections (gzip of each section alone):");
    for section in sections(&bytes)? {
        println!(
            "  {:<28} {:>10} B raw {:>10} B gzip",
            section.name, section.bytes, section.gzip
        );
    }

    let (bodies, mut names) = function_bodies(&bytes)?;
    if names.is_empty() {
        let map = path.with_extension("symbols");
        if map.is_file() {
            names = read_symbol_map(&map)?;
        }
    }
    let mut by_crate: HashMap<String, (usize, usize)> = HashMap::new();
    let mut functions: Vec<(usize, String)> = Vec::new();
    for (index, size) in bodies.iter().enumerate() {
        let Some(size) = *size else { continue };
        let name = u32::try_from(index)
            .ok()
            .and_then(|i| names.get(&i))
            .map_or_else(
                || format!("wasm-function[{index}]"),
                |raw| format!("{:#}", rustc_demangle::demangle(raw)),
            );
        let entry = by_crate.entry(crate_of(&name)).or_default();
        entry.0 += size;
        entry.1 += 1;
        functions.push((size, name));
    }
    let code: usize = functions.iter().map(|(size, _)| size).sum();
    let mut crates: Vec<(String, (usize, usize))> = by_crate.into_iter().collect();
    crates.sort_by_key(|(_, (size, _))| std::cmp::Reverse(*size));
    println!(
        "\ncode by crate ({} functions, {code} B of bodies):",
        functions.len()
    );
    for (krate, (size, count)) in crates.iter().take(30) {
        #[expect(clippy::cast_precision_loss, reason = "a percentage to print")]
        let share = 100.0 * *size as f64 / code.max(1) as f64;
        println!("  {krate:<28} {size:>10} B {share:>5.1} % {count:>6} functions");
    }
    functions.sort_by_key(|(size, _)| std::cmp::Reverse(*size));
    println!("\nlargest {top} functions:");
    for (size, name) in functions.iter().take(top) {
        let shown: String = name.chars().take(110).collect();
        println!("  {size:>8} B  {shown}");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::crate_of;

    #[test]
    fn crates_of_demangled_names() {
        assert_eq!(crate_of("egui::ui::Ui::add"), "egui");
        assert_eq!(
            crate_of("<serde_json::de::Deserializer<R> as serde::Deserializer>::deserialize_any"),
            "serde_json"
        );
        assert_eq!(crate_of("<&mut T as core::fmt::Display>::fmt"), "T");
        assert_eq!(crate_of("<dyn core::any::Any>::type_id"), "core");
    }
}
