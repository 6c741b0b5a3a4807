//! The calibration data readers' unit tests.

use super::*;

fn tensile(text: &str) -> Result<TensileData, HostError> {
    parse_tensile(Path::new("t.csv"), text.as_bytes())
}

fn line_of(e: HostError) -> (Option<usize>, String) {
    match e {
        HostError::Input { line, message, .. } => (line, message),
        other => panic!("not an input error: {other}"),
    }
}

#[test]
fn groups_by_rate_and_reads_stretch() {
    let d =
        tensile("strain_rate_per_s,time_s,nominal_stress_pa\n0.01,1,10\n0.02,1,20\n0.01,2,11\n")
            .unwrap();
    assert_eq!(d.curves.len(), 2);
    assert_eq!(d.curves[0].time_s, vec![1.0, 2.0]);
    assert_eq!(d.curves[0].lines, vec![2, 4]);
    assert_eq!(d.last_line, 4);
    let d = tensile("stretch,strain_rate_per_s,nominal_stress_pa\n2.0,0.01,5\n").unwrap();
    assert!((d.curves[0].time_s[0] - 2.0_f64.ln() / 0.01).abs() < 1e-12);
}

#[test]
fn comments_keep_physical_line_numbers() {
    let e = tensile("# synthetic\n# more\nstrain_rate_per_s,time_s,nominal_stress_pa\n0.01,1,x\n")
        .unwrap_err();
    let (line, msg) = line_of(e);
    assert_eq!(line, Some(4), "{msg}");
}

#[test]
fn errors_name_the_line() {
    let h = "strain_rate_per_s,time_s,nominal_stress_pa\n";
    let cases = [
        (format!("{h}0.01,1,10\n0.01,1,11\n"), 3, "does not increase"),
        (
            format!("{h}0.01,1,10\n0.01,0.5,11\n"),
            3,
            "does not increase",
        ),
        (format!("{h}0.01,1,NaN\n"), 2, "finite"),
        (format!("{h}0.01,1,abc\n"), 2, "not a number"),
        (format!("{h}0.01,1\n"), 2, "fields"),
        (format!("{h}-0.01,1,1\n"), 2, "> 0"),
        (format!("{h}0.01,-1,1\n"), 2, "≥ 0"),
        (
            "strain_rate_per_s,time_s\n0.01,1\n".to_string(),
            1,
            "nominal_stress_pa",
        ),
        (
            "strain_rate_per_s,nominal_stress_pa\n".to_string(),
            1,
            "time_s",
        ),
        (h.to_string(), 1, "no data"),
        (String::new(), 1, "empty"),
    ];
    for (text, want, needle) in cases {
        let (line, msg) = line_of(tensile(&text).unwrap_err());
        assert_eq!(line, Some(want), "{text:?}: {msg}");
        assert!(msg.contains(needle), "{text:?}: {msg}");
    }
}

#[test]
fn lines_are_physical_after_comments_blank_lines_and_crlf() {
    let text = "# a\r\n\r\nstrain_rate_per_s,time_s,nominal_stress_pa\r\n0.01,1,1\r\n# b\r\n\r\n0.01,2,x\r\n";
    let (line, msg) = line_of(tensile(text).unwrap_err());
    assert_eq!(line, Some(7), "{msg}");
    let d = tensile("# a\n\nstrain_rate_per_s,time_s,nominal_stress_pa\n\n0.01,1,1\n").unwrap();
    assert_eq!(d.curves[0].lines, vec![5]);
    let (line, _) = line_of(tensile("# a\n\nstrain_rate_per_s,time_s\n").unwrap_err());
    assert_eq!(line, Some(3), "the header's line");
}

#[test]
fn permittivity_errors() {
    let p = |s: &str| parse_permittivity(Path::new("p.csv"), s.as_bytes());
    assert_eq!(
        p("stretch,eps_r\n1,6.2\n2,5.9\n").unwrap().eps_r,
        vec![6.2, 5.9]
    );
    let (line, _) = line_of(p("stretch,eps_r\n1,6.2\n2,inf\n").unwrap_err());
    assert_eq!(line, Some(3));
    let (line, msg) = line_of(p("stretch\n1\n").unwrap_err());
    assert_eq!(line, Some(1));
    assert!(msg.contains("eps_r"));
    let (line, _) = line_of(p("stretch,eps_r\n0,6\n").unwrap_err());
    assert_eq!(line, Some(2));
}

#[test]
fn a_long_line_is_refused_at_its_line() {
    let mut text = b"# a\nstrain_rate_per_s,time_s,nominal_stress_pa\n0.01,1,1\n".to_vec();
    text.extend(std::iter::repeat_n(b'9', 70_000));
    let (line, msg) = line_of(parse_tensile(Path::new("t.csv"), text.as_slice()).unwrap_err());
    assert_eq!(line, Some(4), "{msg}");
    assert!(
        msg.contains("longer than 64 KiB") && msg.len() < 200,
        "{msg}"
    );
    let (line, _) =
        line_of(parse_permittivity(Path::new("p.csv"), vec![b'1'; 70_000].as_slice()).unwrap_err());
    assert_eq!(line, Some(1));
}

#[test]
fn invalid_utf8_names_the_column() {
    let text = b"stretch,eps_r\n1,\xff\n";
    let (line, msg) = line_of(parse_permittivity(Path::new("p.csv"), &text[..]).unwrap_err());
    assert_eq!(line, Some(2), "{msg}");
    assert!(msg.contains("column `eps_r`: invalid UTF-8"), "{msg}");
}
