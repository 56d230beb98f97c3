"""``batch --scheduler tls://...`` on a real TLS Dask cluster: the
certificates are made here with the ``openssl`` command; the batch flies with the cluster's
CA and a client certificate it signed, and is refused (one line, exit 2, nothing created)
without certificates or with a certificate from another CA."""

from __future__ import annotations

import shutil
import subprocess

import pytest
import yaml

from tests.e2e.test_batch_faults import kin
from tests.helpers.cli import assert_bad_input, cli_here
from tracker.batch.results import Results

OPENSSL = shutil.which("openssl")
pytestmark = pytest.mark.skipif(OPENSSL is None, reason="no openssl command to make certificates")
LEAF_EXT = (
    "basicConstraints=CA:FALSE\n"
    "keyUsage=digitalSignature,keyEncipherment\n"
    "extendedKeyUsage=serverAuth,clientAuth\n"
    "subjectAltName=DNS:localhost,IP:127.0.0.1\n"
)


def openssl(*args, cwd):
    subprocess.run([OPENSSL, *args], cwd=cwd, check=True, capture_output=True)


def authority(d, name: str) -> dict:
    """A CA and one certificate it signed (used by scheduler, workers and client alike)."""
    d.mkdir()
    openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj",
            f"/CN={name} CA", "-keyout", "ca.key", "-out", "ca.pem", cwd=d)  # fmt: skip
    openssl("req", "-newkey", "rsa:2048", "-nodes", "-subj", "/CN=localhost",
            "-keyout", "node.key", "-out", "node.csr", cwd=d)  # fmt: skip
    (d / "leaf.ext").write_text(LEAF_EXT)
    openssl("x509", "-req", "-in", "node.csr", "-CA", "ca.pem", "-CAkey", "ca.key",
            "-CAcreateserial", "-days", "1", "-extfile", "leaf.ext", "-out", "node.pem",
            cwd=d)  # fmt: skip
    return {k: str(d / f) for k, f in (("ca", "ca.pem"), ("cert", "node.pem"), ("key", "node.key"))}


@pytest.fixture(scope="module")
def tls_cluster(tmp_path_factory):
    from distributed import LocalCluster
    from distributed.security import Security

    base = tmp_path_factory.mktemp("tls")
    good, rogue = authority(base / "good", "good"), authority(base / "rogue", "rogue")
    sec = Security(
        tls_ca_file=good["ca"],
        tls_scheduler_cert=good["cert"],
        tls_scheduler_key=good["key"],
        tls_worker_cert=good["cert"],
        tls_worker_key=good["key"],
        tls_client_cert=good["cert"],
        tls_client_key=good["key"],
        require_encryption=True,
    )
    with LocalCluster(
        n_workers=1,
        threads_per_worker=1,
        processes=True,
        protocol="tls://",
        host="127.0.0.1",
        security=sec,
        dashboard_address=None,
    ) as cluster:
        assert cluster.scheduler_address.startswith("tls://")
        yield cluster.scheduler_address, good, rogue


def tls_args(c: dict) -> list[str]:
    return ["--tls-ca-file", c["ca"], "--tls-cert", c["cert"], "--tls-key", c["key"]]


def test_a_batch_flies_on_a_tls_cluster_with_its_certificates(tls_cluster, tmp_path, capsys):
    address, good, _ = tls_cluster
    scn = tmp_path / "scn.yaml"
    scn.write_text(yaml.safe_dump(kin(20, 2)))
    out = tmp_path / "out"
    res = cli_here(capsys, "batch", scn, "--scheduler", address, *tls_args(good), "--out", out)
    assert res.rc == 0, res.err
    rows = Results.open_read_only(out / "results.sqlite").rows()
    assert [r["status"] for r in rows] == ["completed", "completed"]


@pytest.mark.parametrize("who", ["no certificates", "another CA"])
def test_a_client_the_cluster_does_not_trust_is_refused(tls_cluster, tmp_path, capsys, who):
    address, _, rogue = tls_cluster
    scn = tmp_path / "scn.yaml"
    scn.write_text(yaml.safe_dump(kin(20, 2)))
    out = tmp_path / "out"
    extra = tls_args(rogue) if who == "another CA" else []
    res = cli_here(capsys, "batch", scn, "--scheduler", address, *extra, "--out", out, "--quiet")
    assert_bad_input(res, "--scheduler", address, "cannot connect", nothing_at=out)
    assert not out.exists()
