<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef><constantsdef><gravity x="0.855" y="0" z="-9.773"/><rhop0 value="1000"/><hswl value="0" auto="true"/><gamma value="7"/><speedsystem value="0" auto="true"/><coefsound value="20"/><speedsound value="0" auto="true"/><coefh value="1.0"/><cflnumber value="0.2"/></constantsdef>
<mkconfig boundcount="240" fluidcount="9"/><geometry><definition dp="0.1"><pointmin x="-5" y="0" z="-5"/><pointmax x="5" y="0" z="5"/></definition>
<commands><mainlist><setdrawmode mode="full"/><setmkbound mk="0"/><drawbox><boxfill>bottom</boxfill><point x="-4" y="-1" z="-3"/><size x="8" y="2" z="7"/></drawbox>
<setmkfluid mk="0"/><drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="0"/><size x="4" y="2" z="1"/></drawbox><setmkbound mk="0"/><drawline><point x="4.1" y="0" z="-1"/><point x="4.1" y="0" z="3"/></drawline>
</mainlist></commands></geometry></casedef><execution><parameters/></execution></case>