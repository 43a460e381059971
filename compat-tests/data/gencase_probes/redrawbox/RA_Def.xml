<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef>
<constantsdef><lattice bound="1" fluid="1" /><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" /><hswl value="0" auto="true" /><gamma value="7" /><speedsystem value="0" auto="true" /><coefsound value="20" /><speedsound value="0" auto="true" /><coefh value="1.2" /><cflnumber value="0.2" /></constantsdef>
<mkconfig boundcount="240" fluidcount="9" />
<geometry><definition dp="1"><pointref x="0" y="0" z="0" /><pointmin x="0" y="0" z="0" /><pointmax x="8" y="0" z="4" /></definition>
<commands><mainlist>
<setdrawmode mode="full" /><setmkbound mk="0" /><drawbox><boxfill>solid</boxfill><point x="5" y="0" z="3" /><size x="4" y="0" z="2" /></drawbox><setmkfluid mk="1" /><redraw /><setmkbound mk="3" /><redraw mkfluid="1" />
</mainlist></commands></geometry></casedef>
<execution><parameters><parameter key="TimeMax" value="1" /><parameter key="TimeOut" value="0.1" /></parameters></execution></case>