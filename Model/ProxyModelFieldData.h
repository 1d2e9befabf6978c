/**
 * @brief   Forwarding header: the proxies' field-data reader and writer moved to the contract
 *          module (Contract/ProxyFieldData.h, namespace proxyimages::fielddata). This name and
 *          namespace (proxyimages::modeldata) stay for the code not converted yet.
 */
#ifndef ProxyModelFieldData_h
#define ProxyModelFieldData_h

#include "ProxyFieldData.h"

namespace proxyimages
{
namespace modeldata = fielddata;
}

#endif
