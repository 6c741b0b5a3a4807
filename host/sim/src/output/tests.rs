use super::*;
use std::fs;
use std::sync::{Mutex, MutexGuard};

/// One test at a time: a transaction is the process's, and would gather the files of tests
/// running beside it.
fn serial() -> MutexGuard<'static, ()> {
    static LOCK: Mutex<()> = Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn failed_write_leaves_nothing() {
    let _serial = serial();
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("out.csv");
    let r = write_file(&target, |w| {
        w.write_all(b"partial")?;
        Err(io::Error::other("boom"))
    });
    assert!(r.unwrap_err().to_string().contains("boom"));
    assert!(names(dir.path()).is_empty());
}

#[test]
fn complete_write_appears_outside_a_transaction() {
    let _serial = serial();
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("out.csv");
    write_file(&target, |w| w.write_all(b"a,b\n")).unwrap();
    assert_eq!(fs::read_to_string(&target).unwrap(), "a,b\n");
    assert_eq!(names(dir.path()), ["out.csv"]);
}

#[test]
fn a_transaction_commits_all_or_none() {
    let _serial = serial();
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    let failed: Result<(), HostError> = transaction(|| {
        write_file(&a, |w| w.write_all(b"a"))?;
        assert!(!a.exists(), "not before the commit");
        write_file(&b, |_| Err(io::Error::other("disk full")))
    });
    assert!(failed.is_err());
    assert!(names(dir.path()).is_empty());
    transaction(|| {
        write_file(&a, |w| w.write_all(b"a"))?;
        write_file(&b, |w| w.write_all(b"b"))
    })
    .unwrap();
    assert_eq!(names(dir.path()), ["a", "b"]);
}

#[test]
fn directories_are_not_targets() {
    let _serial = serial();
    let dir = tempfile::tempdir().unwrap();
    let e = check_writable(dir.path()).unwrap_err().to_string();
    assert!(e.contains("names a directory"), "{e}");
    let file = dir.path().join("f");
    fs::write(&file, "x").unwrap();
    let e = check_writable(&file.join("x.csv")).unwrap_err().to_string();
    assert!(e.contains("is not a directory"), "{e}");
    check_writable(&dir.path().join("x.csv")).unwrap();
    assert_eq!(names(dir.path()), ["f"]);
}

#[test]
fn missing_directory_is_reported() {
    let _serial = serial();
    let e = write_file(Path::new("/nonexistent-dir/x.csv"), |_| Ok(())).unwrap_err();
    assert!(e.to_string().contains("does not exist"), "{e}");
}

/// The directory is opened once, when the output is checked: a directory on the path swapped
/// for a link to another one while the output is written does not redirect the file.
#[cfg(unix)]
#[test]
fn a_directory_swapped_for_a_link_does_not_redirect_the_file() {
    let _serial = serial();
    let root = tempfile::tempdir().unwrap();
    let (work, moved, victim) = (
        root.path().join("work"),
        root.path().join("moved"),
        root.path().join("victim"),
    );
    fs::create_dir(&work).unwrap();
    fs::create_dir(&victim).unwrap();
    fs::write(victim.join("passwd"), "root:x:0:0\n").unwrap();
    write_file(&work.join("passwd"), |w| {
        fs::rename(&work, &moved)?;
        std::os::unix::fs::symlink(&victim, &work)?;
        w.write_all(b"t,x\n")
    })
    .unwrap();
    assert_eq!(
        fs::read_to_string(victim.join("passwd")).unwrap(),
        "root:x:0:0\n"
    );
    assert_eq!(names(&victim), ["passwd"]);
    assert_eq!(fs::read_to_string(moved.join("passwd")).unwrap(), "t,x\n");
    assert_eq!(names(&moved), ["passwd"]);
}

/// A target replaced by a link between the check and the commit is refused, and nothing is
/// written.
#[cfg(unix)]
#[test]
fn a_target_replaced_by_a_link_is_refused_at_the_commit() {
    let _serial = serial();
    let dir = tempfile::tempdir().unwrap();
    let (target, other) = (dir.path().join("out"), dir.path().join("other"));
    fs::write(&other, "keep\n").unwrap();
    let e = write_file(&target, |w| {
        std::os::unix::fs::symlink(&other, &target)?;
        w.write_all(b"new\n")
    })
    .unwrap_err();
    assert!(e.to_string().contains("was replaced"), "{e}");
    assert_eq!(fs::read_to_string(&other).unwrap(), "keep\n");
    assert_eq!(names(dir.path()), ["other", "out"]);
}
