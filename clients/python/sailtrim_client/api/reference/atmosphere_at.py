from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.atmosphere_response import AtmosphereResponse
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    altitude_m: str | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    params["altitude_m"] = altitude_m

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/atmosphere",
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> AtmosphereResponse | Problem | None:
    if response.status_code == 200:
        response_200 = AtmosphereResponse.from_dict(response.json())

        return response_200

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[AtmosphereResponse | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    altitude_m: str | Unset = UNSET,
) -> Response[AtmosphereResponse | Problem]:
    """US Standard Atmosphere 1976 at one altitude.

    Args:
        altitude_m (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AtmosphereResponse | Problem]
    """

    kwargs = _get_kwargs(
        altitude_m=altitude_m,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    altitude_m: str | Unset = UNSET,
) -> AtmosphereResponse | Problem | None:
    """US Standard Atmosphere 1976 at one altitude.

    Args:
        altitude_m (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AtmosphereResponse | Problem
    """

    return sync_detailed(
        client=client,
        altitude_m=altitude_m,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    altitude_m: str | Unset = UNSET,
) -> Response[AtmosphereResponse | Problem]:
    """US Standard Atmosphere 1976 at one altitude.

    Args:
        altitude_m (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[AtmosphereResponse | Problem]
    """

    kwargs = _get_kwargs(
        altitude_m=altitude_m,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    altitude_m: str | Unset = UNSET,
) -> AtmosphereResponse | Problem | None:
    """US Standard Atmosphere 1976 at one altitude.

    Args:
        altitude_m (str | Unset):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        AtmosphereResponse | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            altitude_m=altitude_m,
        )
    ).parsed
