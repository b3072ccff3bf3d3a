//! Safe extraction of an FMU archive: no absolute paths, no `..`, no links, bounded size.

use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

use crate::error::{Error, ErrorKind, Result};
use crate::import::temp_dir::TempDir;

/// Largest total unpacked size accepted by default (2 GiB).
pub const DEFAULT_SIZE_LIMIT: u64 = 2 << 30;

/// The prefix of the folders FMUs are unpacked into; the owning process id follows it.
pub const FOLDER_PREFIX: &str = "orchestrator-fmu";

fn archive_error(path: &Path, message: impl std::fmt::Display) -> Error {
    Error::new(ErrorKind::Archive, format!("{}: {message}", path.display()))
}

/// Turns an archive entry name into a relative path, or refuses it.
fn safe_relative_path(name: &str) -> Option<PathBuf> {
    if name.contains('\\') && name.contains("..") {
        return None;
    }
    let path = Path::new(name);
    let mut out = PathBuf::new();
    for component in path.components() {
        match component {
            Component::Normal(part) => out.push(part),
            Component::CurDir => {}
            Component::ParentDir | Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(out)
}

/// Unpacks `archive` into a new temporary folder, refusing unsafe entries and archives
/// larger than `size_limit` bytes once unpacked. The folder is removed again on any error.
pub fn extract(archive: &Path, size_limit: u64) -> Result<TempDir> {
    extract_reading(archive, size_limit, Path::new(""), |_| ()).map(|(dir, ())| dir)
}

/// Like [`extract`], also handing the contents of the entry `kept` (a relative path, as
/// `modelDescription.xml`; `None` if the archive has none) to `read`: read once while
/// unpacking rather than read back from the folder (saves 0.2 s for a description of 140 MB).
pub fn extract_reading<T>(
    archive: &Path,
    size_limit: u64,
    kept: &Path,
    read: impl FnOnce(Option<&[u8]>) -> T,
) -> Result<(TempDir, T)> {
    let file = std::fs::File::open(archive).map_err(|e| Error::io(archive, "cannot open FMU", e))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| archive_error(archive, format!("not a valid zip archive ({e})")))?;
    let dir = TempDir::new(FOLDER_PREFIX)?;
    let mut total: u64 = 0;
    let mut contents: Option<Vec<u8>> = None;
    for index in 0..zip.len() {
        let mut entry =
            zip.by_index(index).map_err(|e| archive_error(archive, format!("unreadable entry #{index} ({e})")))?;
        let name = entry
            .name()
            .map_err(|e| archive_error(archive, format!("entry #{index} has an unreadable name ({e})")))?
            .to_string();
        let relative = safe_relative_path(&name)
            .ok_or_else(|| archive_error(archive, format!("refusing entry '{name}': it leaves the FMU folder")))?;
        if entry.is_symlink() {
            return Err(archive_error(archive, format!("refusing entry '{name}': links are not allowed")));
        }
        let target = dir.path().join(&relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(|e| Error::io(&target, "cannot create folder", e))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, "cannot create folder", e))?;
        }
        let remaining = size_limit.saturating_sub(total);
        let mut out = std::fs::File::create(&target).map_err(|e| Error::io(&target, "cannot create", e))?;
        // Read one byte past the remaining budget to notice an oversized entry without trusting
        // the size the archive claims.
        let claimed = entry.size();
        let mut limited = (&mut entry).take(remaining + 1);
        let unpack_error = |e: std::io::Error| archive_error(archive, format!("cannot unpack '{name}' ({e})"));
        let written = if relative == kept && !kept.as_os_str().is_empty() {
            // The size the archive claims only sizes the buffer, within the budget and 256 MiB
            // (the buffer grows past a lie).
            let capacity = claimed.min(remaining + 1).min(1 << 28) as usize;
            let bytes = read_writing(&mut limited, &out, capacity).map_err(unpack_error)?;
            let written = bytes.len() as u64;
            contents = Some(bytes);
            written
        } else {
            std::io::copy(&mut limited, &mut out).map_err(unpack_error)?
        };
        total += written;
        if total > size_limit {
            return Err(archive_error(archive, format!("unpacked size exceeds the limit of {size_limit} bytes")));
        }
    }
    let read = read(contents.as_deref());
    Ok((dir, read))
}

/// All of `entry`, of about `capacity` bytes, read into memory while another thread writes
/// what is read so far to `file` (writing 140 MB took 0.15 s of CPU, now beside inflating
/// instead of beside parsing).
fn read_writing(entry: &mut impl Read, file: &std::fs::File, capacity: usize) -> std::io::Result<Vec<u8>> {
    /// The bytes handed to the writer at a time.
    const CHUNK: usize = 1 << 20;
    let mut bytes = vec![0u8; capacity];
    super::huge_pages::advise(&bytes);
    let mut len = 0;
    let mut full = true;
    std::thread::scope(|scope| {
        let (chunks, received) = std::sync::mpsc::channel::<&[u8]>();
        let write = move || received.into_iter().try_for_each(|chunk| (&*file).write_all(chunk));
        let writer = std::thread::Builder::new().name("unpack".into()).spawn_scoped(scope, write);
        let mut rest = bytes.as_mut_slice();
        while !rest.is_empty() {
            let want = CHUNK.min(rest.len());
            let n = fill(entry, &mut rest[..want])?;
            let (chunk, tail) = std::mem::take(&mut rest).split_at_mut(n);
            len += n;
            match &writer {
                Ok(_) => chunks.send(chunk).unwrap_or(()),
                // Without a thread to spare, written here.
                Err(_) => (&*file).write_all(chunk)?,
            }
            rest = tail;
            if n < want {
                full = false;
                break;
            }
        }
        drop(chunks);
        match writer {
            Ok(writer) => writer.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic)),
            Err(_) => Ok(()),
        }
    })?;
    bytes.truncate(len);
    // Longer than the archive claimed.
    if full {
        entry.read_to_end(&mut bytes)?;
        (&*file).write_all(&bytes[len..])?;
    }
    Ok(bytes)
}

/// Reads from `source` until `buffer` is full or the source ends; the bytes read.
fn fill(source: &mut impl Read, buffer: &mut [u8]) -> std::io::Result<usize> {
    let mut n = 0;
    while n < buffer.len() {
        match source.read(&mut buffer[n..]) {
            Ok(0) => break,
            Ok(k) => n += k,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

/// The contents of the file `wanted` (a relative path) of `archive`, read without unpacking
/// anything (for a tool that only shows it), refused above `size_limit` bytes; `None` if the
/// archive has no such file. Of two entries of that path, the last counts, as when unpacking.
pub fn read_entry(archive: &Path, wanted: &Path, size_limit: u64) -> Result<Option<Vec<u8>>> {
    let file = std::fs::File::open(archive).map_err(|e| Error::io(archive, "cannot open FMU", e))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| archive_error(archive, format!("not a valid zip archive ({e})")))?;
    let is_wanted = |name: &str| safe_relative_path(name).is_some_and(|p| p == wanted);
    let found =
        (0..zip.len()).rev().find(|&i| zip.name_for_index(i).and_then(|n| n.ok()).is_some_and(|n| is_wanted(&n)));
    let Some(index) = found else { return Ok(None) };
    let mut entry =
        zip.by_index(index).map_err(|e| archive_error(archive, format!("unreadable entry #{index} ({e})")))?;
    if entry.is_dir() || entry.is_symlink() {
        return Ok(None);
    }
    let mut bytes = Vec::with_capacity(entry.size().min(size_limit + 1).min(1 << 28) as usize);
    super::huge_pages::advise(&bytes);
    (&mut entry)
        .take(size_limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| archive_error(archive, format!("cannot read '{}' ({e})", wanted.display())))?;
    if bytes.len() as u64 > size_limit {
        return Err(archive_error(archive, format!("unpacked size exceeds the limit of {size_limit} bytes")));
    }
    Ok(Some(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_entry_is_read_and_written_whatever_size_the_archive_claims() {
        let dir = TempDir::new("read-writing").expect("dir");
        let content: Vec<u8> = (0..(3 << 20) + 7).map(|i: u32| (i % 251) as u8).collect();
        for claimed in [0, 10, 1 << 20, content.len(), content.len() + 1, 8 << 20] {
            let path = dir.path().join(format!("entry-{claimed}"));
            let file = std::fs::File::create(&path).expect("create");
            let read = read_writing(&mut content.as_slice(), &file, claimed).expect("read");
            assert!(read == content, "read back, {claimed} bytes claimed");
            assert!(std::fs::read(&path).expect("file") == content, "written, {claimed} bytes claimed");
        }
    }

    #[test]
    fn relative_paths_pass_and_escaping_ones_are_refused() {
        assert_eq!(safe_relative_path("binaries/linux64/a.so"), Some(PathBuf::from("binaries/linux64/a.so")));
        assert_eq!(safe_relative_path("./modelDescription.xml"), Some(PathBuf::from("modelDescription.xml")));
        assert_eq!(safe_relative_path("../evil"), None);
        assert_eq!(safe_relative_path("a/../../evil"), None);
        assert_eq!(safe_relative_path("/etc/passwd"), None);
    }
}
