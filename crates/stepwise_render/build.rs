//! Cuts egui's two fonts down to the characters Stepwise can show, at build time.
//!
//! Hack (code, labels) and Ubuntu Light (text) together are 671 KB, most of it Cyrillic, box drawing
//! and hinting that nothing here draws; every kilobyte of the web module crosses a lecture hall's
//! Wi-Fi. The kept ranges are listed in [`KEPT`]; a test over every algorithm's text checks that
//! nothing the app writes falls outside them. The subsets drop hinting and the layout tables
//! (`ab_glyph`, which draws egui's text and the exports' labels, reads neither). The Ubuntu Font
//! Licence asks a modified font to carry the original name with "derivative <work>" appended, so
//! the subset of Ubuntu Light is renamed that way.

use std::error::Error;
use std::path::{Path, PathBuf};

use write_fonts::read::collections::IntSet;
use write_fonts::read::tables::name::Name as ReadName;
use write_fonts::read::types::{GlyphId, NameId, Tag};
use write_fonts::read::{FontRef, TableProvider as _};
use write_fonts::tables::name::{Name, NameRecord};
use write_fonts::{FontBuilder, OffsetMarker};

/// The Unicode ranges kept in both fonts: whatever each font has of them. Whole blocks for letters
/// and punctuation; of the symbol blocks (arrows, operators, technical and geometric shapes: 410
/// glyphs and 34 KB of Hack) only the signs a lecture on graphics writes, which keeps the web module
/// about 14 KB (gzip) smaller. A sign missing here fails the fonts test that reads every
/// algorithm's text and the sources; add it then.
const KEPT: &[(u32, u32, &str)] = &[
    (0x0020, 0x007e, "Basic Latin"),
    (
        0x00a0,
        0x00ff,
        "Latin-1 Supplement (accented names, \u{b0}, \u{b1}, \u{b2}, \u{d7})",
    ),
    (0x0300, 0x036f, "combining marks (q\u{304}, x\u{303})"),
    (0x0370, 0x03ff, "Greek"),
    (
        0x1d00,
        0x1dbf,
        "phonetic extensions (modifier letters such as \u{1d40})",
    ),
    (0x2000, 0x206f, "general punctuation"),
    (0x2070, 0x209f, "superscripts and subscripts"),
    (0x20ac, 0x20ac, "the euro sign"),
    (0x2100, 0x214f, "letterlike symbols"),
    (
        0x2190,
        0x2199,
        "the eight arrows and the two double-headed ones",
    ),
    (0x21a6, 0x21a6, "maps to"),
    (0x21a9, 0x21aa, "hooked arrows"),
    (0x21c4, 0x21ca, "paired arrows"),
    (0x21d0, 0x21d5, "double arrows (implies, iff)"),
    (0x21e4, 0x21e5, "arrows to a bar"),
    (
        0x2200,
        0x2209,
        "for all, partial, exists, empty set, increment, nabla, element of",
    ),
    (
        0x220f,
        0x221e,
        "product, sum, minus, slash, ring, bullet, roots, proportional, infinity",
    ),
    (
        0x2220,
        0x222e,
        "angles, divides, parallel, and, or, intersection, union, integrals",
    ),
    (0x2234, 0x2237, "therefore, because, ratio"),
    (0x223c, 0x223d, "tilde operators"),
    (0x2243, 0x2248, "asymptotically equal, approximately equal"),
    (
        0x2260,
        0x2265,
        "not equal, identical, less or equal, greater or equal",
    ),
    (0x226a, 0x226b, "much less, much greater"),
    (0x2282, 0x2287, "subsets and supersets"),
    (
        0x2295,
        0x2299,
        "circled operators (convolution, direct sum)",
    ),
    (0x22a4, 0x22a5, "down and up tacks (perpendicular)"),
    (
        0x22c0,
        0x22c5,
        "n-ary and, or, intersection, union; diamond, dot operator",
    ),
    (0x22ef, 0x22ef, "midline ellipsis"),
    (0x2300, 0x2300, "diameter"),
    (0x2308, 0x230b, "ceiling and floor"),
    (0x23ce, 0x23ce, "return symbol"),
    (0x25a0, 0x25a1, "squares"),
    (0x25b2, 0x25b3, "up triangles"),
    (0x25b6, 0x25b7, "right triangles (play)"),
    (0x25bc, 0x25bd, "down triangles"),
    (0x25c0, 0x25c1, "left triangles"),
    (0x25c6, 0x25c7, "diamonds"),
    (0x25cb, 0x25cb, "circle"),
    (0x25ce, 0x25cf, "bullseye, black circle"),
    (0x25ef, 0x25ef, "large circle"),
    (0x2713, 0x2717, "check and cross marks"),
    (0x27e8, 0x27e9, "angle brackets"),
    (0xfffd, 0xfffd, "replacement character"),
];

/// What a renamed font's name records get appended (the licence's "derivative X").
const DERIVATIVE: &str = " derivative Stepwise";

fn main() -> Result<(), Box<dyn Error>> {
    println!("cargo::rerun-if-changed=build.rs");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").ok_or("OUT_DIR is not set")?);
    subset(
        epaint_default_fonts::HACK_REGULAR,
        &out.join("hack-subset.ttf"),
        false,
    )?;
    subset(
        epaint_default_fonts::UBUNTU_LIGHT,
        &out.join("ubuntu-light-subset.ttf"),
        true,
    )?;
    Ok(())
}

/// Writes the subset of `font` to `path`, renamed when `rename`.
fn subset(font: &[u8], path: &Path, rename: bool) -> Result<(), Box<dyn Error>> {
    let font = FontRef::new(font)?;
    let mut unicodes = IntSet::<u32>::empty();
    for &(first, last, _) in KEPT {
        unicodes.insert_range(first..=last);
    }
    let mut drop_tables = IntSet::<Tag>::empty();
    for tag in [
        b"GSUB", b"GPOS", b"GDEF", b"hdmx", b"VDMX", b"DSIG", b"TTFA", b"kern", b"LTSH", b"PCLT",
    ] {
        drop_tables.insert(Tag::new(tag));
    }
    let mut name_ids = IntSet::<NameId>::empty();
    name_ids.insert_range(NameId::from(0)..=NameId::from(14));
    let mut name_languages = IntSet::<u16>::empty();
    name_languages.insert(0x0409);
    let mut layout_scripts = IntSet::<Tag>::empty();
    layout_scripts.invert();
    let plan = skera::Plan::new(
        &IntSet::<GlyphId>::empty(),
        &unicodes,
        &font,
        skera::SubsetFlags::SUBSET_FLAGS_NO_HINTING
            | skera::SubsetFlags::SUBSET_FLAGS_NOTDEF_OUTLINE,
        &drop_tables,
        &layout_scripts,
        &IntSet::<Tag>::empty(),
        &name_ids,
        &name_languages,
    );
    let bytes = skera::subset_font(&font, &plan).map_err(|e| format!("subsetting: {e}"))?;
    let bytes = if rename { renamed(&bytes)? } else { bytes };
    std::fs::write(path, bytes)?;
    Ok(())
}

/// The font with " derivative Stepwise" appended to its family, full and PostScript names.
fn renamed(bytes: &[u8]) -> Result<Vec<u8>, Box<dyn Error>> {
    let font = FontRef::new(bytes)?;
    let names: ReadName = font.name()?;
    let data = names.string_data();
    let mut records = Vec::new();
    for record in names.name_record() {
        let text = record.string(data)?.to_string();
        let id = record.name_id();
        let text = if [
            NameId::FAMILY_NAME,
            NameId::FULL_NAME,
            NameId::UNIQUE_ID,
            NameId::TYPOGRAPHIC_FAMILY_NAME,
        ]
        .contains(&id)
        {
            format!("{text}{DERIVATIVE}")
        } else if id == NameId::POSTSCRIPT_NAME {
            // PostScript names have no spaces.
            format!("{text}{}", DERIVATIVE.replace(' ', "-"))
        } else {
            text
        };
        records.push(NameRecord::new(
            record.platform_id(),
            record.encoding_id(),
            record.language_id(),
            id,
            OffsetMarker::new(text),
        ));
    }
    records.sort();
    let table = Name::new(records);
    Ok(FontBuilder::new()
        .add_table(&table)?
        .copy_missing_tables(font)
        .build())
}
