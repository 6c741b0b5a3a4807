//! The `deg` command (being built: see the host issue).
fn main() {
    eprintln!("deg: no commands yet");
    std::process::exit(2);
}
