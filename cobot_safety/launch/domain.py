"""Pick a ROS_DOMAIN_ID that no other run on this host is using.

Different domain ids isolate DDS traffic completely, so every launch (and every
test) gets its own. Two checks, because each alone has a gap:

- a lock file per id, held with flock for the lifetime of the lease: runs of
  this project see each other even before their DDS participants exist, and a
  crashed run releases its lock with its last file descriptor;
- a port probe: any DDS participant on the domain (another project, a ros2
  CLI) holds one of the domain's well-known UDP ports, which we try to bind.
"""

from __future__ import annotations

import errno
import fcntl
import os
import socket
import tempfile
from dataclasses import dataclass
from pathlib import Path

# DDS well-known ports (RTPS spec 9.6.1.1, Fast DDS defaults): PB + DG * domain
# is the multicast discovery port; PB + DG * domain + 10 + 2 * participant the
# unicast discovery port of each participant, and + 11 its user traffic.
PORT_BASE = 7400
DOMAIN_GAIN = 250
PARTICIPANTS_PROBED = 8

# 0 is everyone's default domain; above 101 the ports of a busy domain reach
# into Linux's ephemeral port range, where they may collide with clients.
DEFAULT_FIRST_ID = 1
DEFAULT_LAST_ID = 101
MAX_DOMAIN_ID = 232


class DomainUnavailableError(RuntimeError):
    """No ROS_DOMAIN_ID could be leased, or an explicit one is invalid."""


@dataclass
class DomainLease:
    """A domain id and the lock that keeps other runs off it until released."""

    domain_id: int
    lock_path: Path | None
    explicit: bool
    shared_with: str | None = None  # who else holds an explicit id, if anyone
    leased_by_parent: bool = False  # an explicit id our parent process holds for us
    _fd: int | None = None

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None

    def __enter__(self) -> DomainLease:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()

    def describe(self) -> str:
        how = "explicit" if self.explicit else "free, leased"
        if self.leased_by_parent:
            how += ", leased by the parent process"
        text = f"ROS_DOMAIN_ID={self.domain_id} ({how}"
        if self.lock_path is not None:
            text += f"; lock {self.lock_path}"
        if self.shared_with:
            text += f"; WARNING: also used by {self.shared_with}"
        return text + ")"


def lock_directory() -> Path:
    """A lock directory every user on the host can share, else a private one."""
    shared = Path(tempfile.gettempdir()) / "cobot_safety-ros-domains"
    try:
        shared.mkdir(mode=0o1777, exist_ok=True)
        if os.access(shared, os.W_OK | os.X_OK):
            return shared
    except OSError:
        pass
    private = Path(tempfile.gettempdir()) / f"cobot_safety-ros-domains-{os.getuid()}"
    private.mkdir(mode=0o700, exist_ok=True)
    return private


def domain_ports(domain_id: int) -> list[int]:
    """The UDP ports a DDS participant on this domain would hold."""
    base = PORT_BASE + DOMAIN_GAIN * domain_id
    ports = [base]
    for participant in range(PARTICIPANTS_PROBED):
        ports += [base + 10 + 2 * participant, base + 11 + 2 * participant]
    return ports


def ports_in_use(domain_id: int) -> list[int]:
    """Which of the domain's well-known ports something on this host has bound."""
    busy = []
    for port in domain_ports(domain_id):
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            try:
                sock.bind(("0.0.0.0", port))
            except OSError as exc:
                if exc.errno == errno.EADDRINUSE:
                    busy.append(port)
                else:
                    raise
    return busy


def _try_lock(path: Path) -> int | None:
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        return None
    os.ftruncate(fd, 0)
    os.write(fd, f"{os.getpid()}\n".encode())
    return fd


def _holder_pid(path: Path) -> int | None:
    try:
        return int(path.read_text().strip())
    except (OSError, ValueError):
        return None


def _holder(path: Path) -> str:
    try:
        return "pid " + path.read_text().strip()
    except OSError:
        return "another run"


def lease_domain_id(
    explicit: int | None = None,
    first: int = DEFAULT_FIRST_ID,
    last: int = DEFAULT_LAST_ID,
) -> DomainLease:
    """Lease a free domain id in [first, last], or take `explicit` as given.

    An explicit id is always honoured (the user wants that domain, e.g. to
    watch it with other tools); if another run holds it, the lease says so.
    """
    locks = lock_directory()
    if explicit is not None:
        if not 0 <= explicit <= MAX_DOMAIN_ID:
            raise DomainUnavailableError(
                f"expected a ROS_DOMAIN_ID in 0..{MAX_DOMAIN_ID}, found {explicit}"
            )
        path = locks / f"domain-{explicit}.lock"
        fd = _try_lock(path)
        shared = None
        if fd is None and _holder_pid(path) == os.getppid():
            # Our parent (a test, a campaign) leased it for us: not shared.
            return DomainLease(explicit, path, explicit=True, leased_by_parent=True)
        if fd is None:
            shared = _holder(path)
        elif busy := ports_in_use(explicit):
            shared = f"a DDS participant on ports {busy[:3]}"
        return DomainLease(explicit, path, explicit=True, shared_with=shared, _fd=fd)

    if not 0 <= first <= last <= MAX_DOMAIN_ID:
        raise DomainUnavailableError(
            f"expected 0 <= first <= last <= {MAX_DOMAIN_ID}, found first={first} last={last}"
        )
    # Start at a pid-dependent offset so that parallel runs rarely contend.
    span = last - first + 1
    start = os.getpid() % span
    for step in range(span):
        domain_id = first + (start + step) % span
        path = locks / f"domain-{domain_id}.lock"
        fd = _try_lock(path)
        if fd is None:
            continue
        if ports_in_use(domain_id):
            os.close(fd)
            continue
        return DomainLease(domain_id, path, explicit=False, _fd=fd)
    raise DomainUnavailableError(
        f"expected a free ROS_DOMAIN_ID in {first}..{last}, found all of them locked "
        f"(lock files in {locks}) or in use by DDS participants"
    )


def environment_note(explicit: int | None, env: dict[str, str] | None = None) -> str | None:
    """A note for the user whose shell exports ROS_DOMAIN_ID: runs lease their
    own id unless told otherwise, so say so rather than surprise them."""
    value = (os.environ if env is None else env).get("ROS_DOMAIN_ID", "")
    if explicit is not None or not value:
        return None
    return (
        f"ignoring ROS_DOMAIN_ID={value} from the environment (every run leases its own); "
        f"pass --domain-id {value} to use it"
    )
