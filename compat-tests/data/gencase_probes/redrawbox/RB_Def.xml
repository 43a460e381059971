<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef>
<constantsdef><lattice bound="1" fluid="1" /><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" /><hswl value="0" auto="true" /><gamma value="7" /><speedsystem value="0" auto="true" /><coefsound value="20" /><speedsound value="0" auto="true" /><coefh value="1.2" /><cflnumber value="0.2" /></constantsdef>
<mkconfig boundcount="240" fluidcount="9" />
<geometry><definition dp="1"><pointref x="0" y="0" z="0" /><pointmin x="0" y="0" z="0" /><pointmax x="20" y="0" z="10" /></definition>
<commands><mainlist>
<setdrawmode mode="full" /><setmkfluid mk="5" /><drawbox><boxfill>solid</boxfill><point x="3" y="0" z="2" /><size x="6" y="0" z="3" /></drawbox><setmkfluid mk="1" /><redrawbox mkfluid="5"><point x="2" y="-1" z="2" /><size x="5" y="2" z="2" /></redrawbox><move x="1" y="0" z="0" /><setboxlimitmode mode="full" /><setmkfluid mk="2" /><redrawbox mkfluid="5"><point x="2.4" y="-1" z="2.6" /><size x="5" y="2" z="2" /></redrawbox>
</mainlist></commands></geometry></casedef>
<execution><parameters><parameter key="TimeMax" value="1" /><parameter key="TimeOut" value="0.1" /></parameters></execution></case>