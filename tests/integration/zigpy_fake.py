"""A zigpy ControllerApplication with a fake radio: real zigpy devices, clusters and ZCL frames.

``send_packet`` receives the serialised ZCL request that zigpy built, records it, and answers the
way the device is set up to: SUCCESS, a ZCL status per attribute, or no answer at all (a sleeping
device). Nothing leaves the process.

Only zigpy's radio-independent API is used, the same from zigpy 0.78 (ZHA's pin in Home Assistant
2025.4) to 2.x, so the tests run on each version's own devices, clusters and answer parsing:
``Cluster.configure_reporting`` returns the ``Configure_Reporting_rsp`` before zigpy 0.92 and
``{ZCLAttributeDef: Status}`` from it.
"""

from __future__ import annotations

import asyncio
from dataclasses import dataclass, field
from typing import Any

import zigpy.application
import zigpy.config
import zigpy.endpoint
import zigpy.types as t
import zigpy.zdo.types as zdo_t
from zigpy.zcl import foundation

CONFIGURE_REPORTING = foundation.GENERAL_COMMANDS[foundation.GeneralCommand.Configure_Reporting]
CONFIGURE_REPORTING_RSP = foundation.GENERAL_COMMANDS[
    foundation.GeneralCommand.Configure_Reporting_rsp
]


@dataclass
class FakeDevice:
    """How a fake device answers: per cluster id, a status (or None for no answer)."""

    ieee: str
    nwk: int
    clusters: dict[int, foundation.Status | None]
    requests: list[tuple[int, list[Any]]] = field(default_factory=list)


class FakeControllerApplication(zigpy.application.ControllerApplication):  # type: ignore[misc]
    """zigpy's application with the radio replaced by answers from ``FakeDevice``s."""

    def __init__(self, devices: list[FakeDevice]) -> None:
        super().__init__(
            {
                zigpy.config.CONF_DEVICE: {zigpy.config.CONF_DEVICE_PATH: "/dev/null"},
                zigpy.config.CONF_DATABASE: None,
                zigpy.config.CONF_STARTUP_ENERGY_SCAN: False,
            }
        )
        self.fakes = {device.nwk: device for device in devices}
        for fake in devices:
            device = self.add_device(t.EUI64.convert(fake.ieee), fake.nwk)
            device.node_desc = zdo_t.NodeDescriptor(
                logical_type=zdo_t.LogicalType.EndDevice,
                complex_descriptor_available=0,
                user_descriptor_available=0,
                reserved=0,
                aps_flags=0,
                frequency_band=zdo_t.NodeDescriptor.FrequencyBand.Freq2400MHz,
                mac_capability_flags=zdo_t.NodeDescriptor.MACCapabilityFlags.AllocateAddress,
                manufacturer_code=4447,
                maximum_buffer_size=82,
                maximum_incoming_transfer_size=82,
                server_mask=0,
                maximum_outgoing_transfer_size=82,
                descriptor_capability_field=0,
            )
            endpoint = device.add_endpoint(1)
            endpoint.profile_id = 260
            endpoint.status = zigpy.endpoint.Status.ZDO_INIT
            for cluster_id in fake.clusters:
                endpoint.add_input_cluster(cluster_id)

    async def send_packet(self, packet: t.ZigbeePacket) -> None:
        fake = self.fakes[packet.dst.address]
        header, payload = foundation.ZCLHeader.deserialize(packet.data.serialize())
        assert header.command_id == foundation.GeneralCommand.Configure_Reporting
        request, _ = CONFIGURE_REPORTING.schema.deserialize(payload)
        fake.requests.append((packet.cluster_id, list(request.config_records)))
        status = fake.clusters[packet.cluster_id]
        if status is None:
            return  # asleep: no answer
        if status == foundation.Status.SUCCESS:
            records = [foundation.ConfigureReportingResponseRecord(status=status)]
        else:
            records = [
                foundation.ConfigureReportingResponseRecord(
                    status=status,
                    direction=foundation.ReportingDirection.SendReports,
                    attrid=record.attrid,
                )
                for record in request.config_records
            ]
        reply_header = foundation.ZCLHeader.general(
            header.tsn,
            foundation.GeneralCommand.Configure_Reporting_rsp,
            direction=foundation.Direction.Server_to_Client,
        )
        body = CONFIGURE_REPORTING_RSP.schema(status_records=records).serialize()
        reply = t.ZigbeePacket(
            src=packet.dst,
            src_ep=packet.dst_ep,
            dst=t.AddrModeAddress(addr_mode=t.AddrMode.NWK, address=0x0000),
            dst_ep=packet.src_ep,
            tsn=header.tsn,
            profile_id=packet.profile_id,
            cluster_id=packet.cluster_id,
            data=t.SerializableBytes(reply_header.serialize() + body),
            lqi=255,
            rssi=-40,
        )
        asyncio.get_running_loop().call_soon(self.packet_received, reply)

    # The radio's other duties are not needed without a radio.
    async def connect(self) -> None:
        """No radio to connect to."""

    async def disconnect(self) -> None:
        """No radio to disconnect from."""

    async def start_network(self) -> None:
        """No network to start."""

    async def force_remove(self, dev: Any) -> None:
        """Nothing to remove."""

    async def add_endpoint(self, descriptor: Any) -> None:
        """No coordinator endpoints."""

    async def permit_ncp(self, time_s: int = 60) -> None:
        """Nothing to permit."""

    async def permit_with_link_key(self, node: Any, link_key: Any, time_s: int = 60) -> None:
        """Nothing to permit."""

    async def write_network_info(self, *, network_info: Any, node_info: Any) -> None:
        """No network information to write."""

    async def load_network_info(self, *, load_devices: bool = False) -> None:
        """No network information to load."""

    async def reset_network_info(self) -> None:
        """No network information to reset."""
