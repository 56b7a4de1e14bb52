"""Domain leases: distinct ids for concurrent runs, busy ports skipped, bad
explicit ids refused."""

from __future__ import annotations

import socket

import pytest

from cobot_safety.launch.domain import (
    DomainUnavailableError,
    domain_ports,
    lease_domain_id,
)


def test_concurrent_leases_get_distinct_ids() -> None:
    leases = [lease_domain_id() for _ in range(5)]
    try:
        ids = [lease.domain_id for lease in leases]
        assert len(set(ids)) == len(ids)
        assert all(1 <= i <= 101 for i in ids)
    finally:
        for lease in leases:
            lease.release()


def test_released_id_can_be_leased_again() -> None:
    with lease_domain_id() as first:
        taken = first.domain_id
    with lease_domain_id(first=taken, last=taken) as again:
        assert again.domain_id == taken


def test_locked_id_is_skipped() -> None:
    with lease_domain_id() as held:
        with pytest.raises(DomainUnavailableError, match="expected a free ROS_DOMAIN_ID"):
            lease_domain_id(first=held.domain_id, last=held.domain_id)


def test_id_with_a_dds_port_in_use_is_skipped() -> None:
    """A participant we did not start (another tool) holds the domain's port."""
    with lease_domain_id() as probe:
        candidate = probe.domain_id
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("0.0.0.0", domain_ports(candidate)[1]))
        with pytest.raises(DomainUnavailableError, match="in use by DDS participants"):
            lease_domain_id(first=candidate, last=candidate)


@pytest.mark.parametrize("bad", [-1, 233, 1000])
def test_explicit_id_out_of_range_is_refused(bad: int) -> None:
    with pytest.raises(
        DomainUnavailableError, match=f"expected a ROS_DOMAIN_ID in 0..232, found {bad}"
    ):
        lease_domain_id(bad)


def test_explicit_id_held_elsewhere_is_honoured_with_a_warning() -> None:
    with lease_domain_id() as held:
        with lease_domain_id(held.domain_id) as explicit:
            assert explicit.domain_id == held.domain_id
            assert explicit.shared_with is not None
            assert "WARNING: also used by pid" in explicit.describe()


def test_explicit_id_leased_by_the_parent_is_not_reported_as_shared() -> None:
    import subprocess
    import sys

    with lease_domain_id() as held:
        code = (
            "from cobot_safety.launch.domain import lease_domain_id;"
            f"lease = lease_domain_id({held.domain_id});"
            "print(lease.describe())"
        )
        out = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True
        ).stdout
    assert "leased by the parent process" in out and "WARNING" not in out


def test_exported_domain_id_is_noted_not_silently_dropped() -> None:
    from cobot_safety.launch.domain import environment_note

    note = environment_note(None, {"ROS_DOMAIN_ID": "5"})
    assert note is not None and "pass --domain-id 5" in note
    assert environment_note(7, {"ROS_DOMAIN_ID": "5"}) is None
    assert environment_note(None, {}) is None
