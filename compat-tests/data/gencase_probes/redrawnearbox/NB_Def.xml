<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef>
<constantsdef><lattice bound="1" fluid="1" /><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" /><hswl value="0" auto="true" /><gamma value="7" /><speedsystem value="0" auto="true" /><coefsound value="20" /><speedsound value="0" auto="true" /><coefh value="1.2" /><cflnumber value="0.2" /></constantsdef>
<mkconfig boundcount="240" fluidcount="9" />
<geometry><definition dp="1"><pointref x="0" y="0" z="0" /><pointmin x="0" y="0" z="0" /><pointmax x="20" y="0" z="10" /></definition>
<commands><mainlist>
<setdrawmode mode="full" />
<setmkbound mk="0" /><drawbox><boxfill>solid</boxfill><point x="5" y="0" z="3" /><size x="10" y="0" z="4" /></drawbox>
<setmkbound mk="1" /><redrawnearbox times="2" targettp="void" bordertp="bound"><point x="8.5" y="-1" z="0" /><size x="3" y="2" z="10" /></redrawnearbox>
<setmkbound mk="2" /><setboxlimitmode mode="full" /><redrawnearbox targettp="void" bordertp="bound" bordermk="0"><point x="0" y="-1" z="8" /><size x="6.4" y="2" z="1" /></redrawnearbox>
<setboxlimitmode mode="inner" /><move x="1" y="0" z="0" /><setmkvoid /><redrawnearbox times="2" targettp="bound" targetmk="0" bordertp="void"><point x="11" y="-1" z="0" /><size x="4" y="2" z="5" /></redrawnearbox>
</mainlist></commands></geometry></casedef>
<execution><parameters><parameter key="TimeMax" value="1" /><parameter key="TimeOut" value="0.1" /></parameters></execution></case>