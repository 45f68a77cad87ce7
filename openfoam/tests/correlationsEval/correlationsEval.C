/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Application
    correlationsEval

Description
    Prints coefficients computed by the compiled correlations
    (pipeCfdDem/correlations/pipeCorrelations.H) as one JSON object, so that
    tests and `run-case models eval` check the C++ itself.

Usage
    correlationsEval MODEL [--re X] [--omega-star X] [--spin-star X]
                           [--beta X] [--re-r X]
    MODEL: difelice | loth | saffman-mei | magnus | torque | crowe
\*---------------------------------------------------------------------------*/

#include "pipeCorrelations.H"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

using namespace Foam::pipeCfdDem::correlations;

namespace
{

int usage(const char* why)
{
    std::fprintf
    (
        stderr,
        "correlationsEval: %s\n"
        "usage: correlationsEval MODEL [--re X] [--omega-star X]"
        " [--spin-star X] [--beta X] [--re-r X]\n"
        "MODEL: difelice | loth | saffman-mei | magnus | torque | crowe\n",
        why
    );
    return 2;
}

void printJson(const std::map<std::string, double>& values)
{
    std::printf("{");
    const char* sep = "";
    for (const auto& kv : values)
    {
        std::printf("%s\"%s\": %.17g", sep, kv.first.c_str(), kv.second);
        sep = ", ";
    }
    std::printf("}\n");
}

} // End anonymous namespace


int main(int argc, char* argv[])
{
    if (argc < 2)
    {
        return usage("no model given");
    }
    const std::string model(argv[1]);

    std::map<std::string, double> in
    {
        {"--re", 0}, {"--omega-star", 0}, {"--spin-star", 0},
        {"--beta", 0}, {"--re-r", 0}
    };
    for (int i = 2; i < argc; i += 2)
    {
        auto it = in.find(argv[i]);
        if (it == in.end() || i + 1 >= argc)
        {
            return usage("unknown option or missing value");
        }
        char* end = nullptr;
        it->second = std::strtod(argv[i + 1], &end);
        if (end == argv[i + 1] || *end != '\0')
        {
            return usage("option value is not a number");
        }
    }
    const double Re = in["--re"];

    if (model == "difelice")
    {
        printJson({{"Cd0", diFeliceCd0(Re)}, {"chi", diFeliceChi(Re)}});
    }
    else if (model == "loth")
    {
        printJson
        ({
            {"C_L_shear", lothShearLift(Re, in["--omega-star"])},
            {"C_L_spin", lothSpinLift(Re, in["--spin-star"])}
        });
    }
    else if (model == "saffman-mei")
    {
        printJson
        ({
            {"C_ls", saffmanMeiCls(Re, in["--beta"])},
            {"C_L_equivalent", saffmanMeiLiftCoefficient(Re, in["--beta"])}
        });
    }
    else if (model == "magnus")
    {
        printJson({{"C_lm", magnusClm(Re, in["--re-r"])}});
    }
    else if (model == "torque")
    {
        printJson({{"C_R", dennisCR(in["--re-r"])}});
    }
    else if (model == "crowe")
    {
        printJson({{"f_p", croweFp(Re)}, {"C_eps3", croweCeps3(Re)}});
    }
    else
    {
        return usage("unknown model");
    }
    return 0;
}
