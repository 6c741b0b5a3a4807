//! modelDescription.xml and the docs' variables table, written from [`variables::all`]; the GUID
//! is a hash of the description, so a binary accepts only the description it was built with.

use crate::log::CATEGORIES;
use crate::variables::{self, Kind, Role, Variable};
use core::fmt::{self, Display, Write};

/// The model identifier: the binary is binaries/linux64/deg.so.
pub const MODEL_IDENTIFIER: &str = "deg";

fn causality(role: &Role) -> &'static str {
    match role {
        Role::Input(_) => "input",
        Role::Output(_) => "output",
        _ => "parameter",
    }
}

/// Text with XML's special characters escaped (for attribute values).
struct Xml<'a>(&'a str);

impl Display for Xml<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            match c {
                '&' => f.write_str("&amp;")?,
                '<' => f.write_str("&lt;")?,
                '>' => f.write_str("&gt;")?,
                '"' => f.write_str("&quot;")?,
                c => f.write_char(c)?,
            }
        }
        Ok(())
    }
}

/// A variable's FMI name: its key, and `[i]` for a list element.
struct Name(Variable);

impl Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0.name)?;
        match self.0.element {
            Some(i) => write!(f, "[{i}]"),
            None => Ok(()),
        }
    }
}

/// Units used, each once, in value-reference order.
fn for_each_unit(mut f: impl FnMut(&str) -> fmt::Result) -> fmt::Result {
    for (i, v) in variables::all().enumerate() {
        let seen = variables::all().take(i).any(|w| w.unit == v.unit);
        if !seen && !v.unit.is_empty() {
            f(v.unit)?;
        }
    }
    Ok(())
}

fn variable(w: &mut impl Write, vr: usize, v: Variable) -> fmt::Result {
    let variability = match (v.role, v.kind) {
        (Role::Input(_), _) | (Role::Output(_), Kind::Real) => "continuous",
        (Role::Output(_), _) => "discrete",
        _ => "fixed",
    };
    write!(
        w,
        "    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" causality=\"{}\" variability=\"{variability}\" description=\"{}\">\n      ",
        Name(v),
        causality(&v.role),
        Xml(v.description)
    )?;
    let output = matches!(v.role, Role::Output(_));
    match v.kind {
        Kind::Real => {
            w.write_str("<Real")?;
            if !v.unit.is_empty() {
                write!(w, " unit=\"{}\"", Xml(v.unit))?;
            }
            if !output {
                write!(w, " start=\"{}\"", v.start)?;
            }
            w.write_str("/>")?;
        }
        Kind::Integer if output => w.write_str("<Integer/>")?,
        Kind::Integer => write!(w, "<Integer start=\"{}\"/>", v.start)?,
        Kind::Enumeration(_) => write!(
            w,
            "<Enumeration declaredType=\"{}\" start=\"{}\"/>",
            Name(v),
            v.start
        )?,
    }
    w.write_str("\n    </ScalarVariable>\n")
}

/// Writes `<TypeDefinitions>`: one enumeration type per enumerated variable.
fn write_type_definitions(w: &mut impl Write) -> fmt::Result {
    w.write_str("  <TypeDefinitions>\n")?;
    for v in variables::all() {
        let Kind::Enumeration(names) = v.kind else {
            continue;
        };
        writeln!(
            w,
            "    <SimpleType name=\"{}\">\n      <Enumeration>",
            Name(v)
        )?;
        for (value, name) in names.iter().enumerate() {
            writeln!(
                w,
                "        <Item name=\"{}\" value=\"{value}\"/>",
                Xml(name)
            )?;
        }
        w.write_str("      </Enumeration>\n    </SimpleType>\n")?;
    }
    w.write_str("  </TypeDefinitions>\n")
}

/// Writes `<ModelStructure>`: every output, both as an output and as an initial unknown.
fn write_model_structure(w: &mut impl Write) -> fmt::Result {
    w.write_str("  <ModelStructure>\n")?;
    for section in ["Outputs", "InitialUnknowns"] {
        writeln!(w, "    <{section}>")?;
        for (i, v) in variables::all().enumerate() {
            if matches!(v.role, Role::Output(_)) {
                writeln!(w, "      <Unknown index=\"{}\"/>", i + 1)?;
            }
        }
        writeln!(w, "    </{section}>")?;
    }
    w.write_str("  </ModelStructure>\n")
}

/// Writes modelDescription.xml with `guid` in it.
pub fn write_description(w: &mut impl Write, guid: &str) -> fmt::Result {
    w.write_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")?;
    writeln!(
        w,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"deg\" guid=\"{guid}\" \
         description=\"A soft dielectric elastomer generator in its harvesting circuit (deg-core, f64, fixed internal step)\" \
         generationTool=\"deg-fmi {}\" variableNamingConvention=\"structured\" numberOfEventIndicators=\"0\">",
        env!("CARGO_PKG_VERSION")
    )?;
    writeln!(
        w,
        "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" canHandleVariableCommunicationStepSize=\"true\" \
         canInterpolateInputs=\"false\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"false\" \
         providesDirectionalDerivative=\"false\"/>"
    )?;
    w.write_str("  <UnitDefinitions>\n")?;
    for_each_unit(|u| writeln!(w, "    <Unit name=\"{u}\"/>"))?;
    w.write_str("  </UnitDefinitions>\n")?;
    write_type_definitions(w)?;
    w.write_str("  <LogCategories>\n")?;
    for (name, description) in CATEGORIES {
        writeln!(
            w,
            "    <Category name=\"{name}\" description=\"{description}\"/>"
        )?;
    }
    w.write_str("  </LogCategories>\n")?;
    w.write_str("  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"0.001\"/>\n")?;
    w.write_str("  <ModelVariables>\n")?;
    for (vr, v) in variables::all().enumerate() {
        variable(w, vr, v)?;
    }
    w.write_str("  </ModelVariables>\n")?;
    write_model_structure(w)?;
    w.write_str("</fmiModelDescription>\n")
}

/// FNV-1a of everything written.
struct Hasher(u64);

impl Write for Hasher {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        for b in s.bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
        Ok(())
    }
}

/// The GUID, "{8-4-4-4-12 hex digits}", as a fixed string.
pub struct Guid([u8; 38]);

impl Guid {
    /// As text.
    pub fn as_str(&self) -> &str {
        core::str::from_utf8(&self.0).unwrap_or("")
    }
    /// As bytes (no NUL).
    pub fn as_bytes(&self) -> &[u8] {
        &self.0
    }
}

/// The GUID: two FNV-1a hashes of the description written with a placeholder GUID.
pub fn guid() -> Guid {
    let mut a = Hasher(0xcbf2_9ce4_8422_2325);
    let mut b = Hasher(0x8422_2325_cbf2_9ce4);
    let _ = write_description(&mut a, "");
    let _ = write_description(&mut b, "");
    let digits = (a.0 as u128) << 64 | b.0 as u128;
    let mut text = *b"{00000000-0000-0000-0000-000000000000}";
    let mut bit = 128;
    for c in text.iter_mut().filter(|c| **c == b'0') {
        bit -= 4;
        *c = b"0123456789abcdef"[(digits >> bit) as usize & 0xf];
    }
    Guid(text)
}

/// The docs' variables table (Markdown).
pub fn write_markdown(w: &mut impl Write) -> fmt::Result {
    w.write_str("| value reference | name | causality | type | unit | start | description |\n")?;
    w.write_str("|---|---|---|---|---|---|---|\n")?;
    for (vr, v) in variables::all().enumerate() {
        let kind = match v.kind {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Enumeration(_) => "Enumeration",
        };
        write!(
            w,
            "| {vr} | `{}` | {} | {kind} | {} | ",
            Name(v),
            causality(&v.role),
            v.unit
        )?;
        match v.kind {
            _ if v.start.is_nan() => {}
            Kind::Enumeration(names) => {
                let start = names.get(v.start as usize).copied().unwrap_or("?");
                write!(w, "{start} (of ")?;
                for (i, n) in names.iter().enumerate() {
                    write!(w, "{}{i} {n}", if i == 0 { "" } else { ", " })?;
                }
                w.write_str(")")?;
            }
            _ => write!(w, "{}", v.start)?,
        }
        w.write_str(" | ")?;
        for c in v.description.chars() {
            if c == '|' {
                w.write_str("\\|")?;
            } else {
                w.write_char(c)?;
            }
        }
        w.write_str(" |\n")?;
    }
    Ok(())
}
