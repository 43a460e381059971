<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:00">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.01">
                <pointmin x="0" y="0" z="0" />
                <pointmax x="2.1" y="2.1" z="0.2" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="solid" />
                    <move x="0" y="0" z="0.04" />
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.05" y="0.05" z="0.02" />
                    </drawbox>
                    <move x="0" y="0" z="-0.02" />
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.5" y="0.5" z="0.02" />
                    </drawbox>
                    <move x="0" y="0" z="-0.02" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="2" y="1.6" z="0.02" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1.5" next="2">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="1.5" next="1">
                    <vel x="-1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <begin mov="3" start="0.1" />
                <mvrect id="3" duration="1.1" next="4">
                    <vel x="0" y="1" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="4" duration="1.1" next="3">
                    <vel x="0" y="-1" z="0" units_comment="m/s" />
                </mvrect>
                <objreal ref="2">
                    <begin mov="1" start="0.2" />
                    <mvrect id="1" duration="0.45" next="2">
                        <vel x="1" y="0" z="0" units_comment="m/s" />
                    </mvrect>
                    <mvrect id="2" duration="0.45" next="3">
                        <vel x="0" y="1" z="0" units_comment="m/s" />
                    </mvrect>
                    <mvrect id="3" duration="0.45" next="4">
                        <vel x="-1" y="0" z="0" units_comment="m/s" />
                    </mvrect>
                    <mvrect id="4" duration="0.45" next="1">
                        <vel x="0" y="-1" z="0" units_comment="m/s" />
                    </mvrect>
                </objreal>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="10" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="68299" nb="68299" nbf="65442" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="0" />
                    <posmax x="2" y="1.6" z="0.06" />
                </positions>
                <fixed count="65442" id="0-65441" mkcount="1" mkvalues="10" />
                <moving count="2857" id="65442-68298" mkcount="2" mkvalues="11-12" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="65442" />
            <moving mkbound="1" mk="11" begin="65442" count="2801" refmotion="0" />
            <moving mkbound="2" mk="12" begin="68243" count="56" refmotion="1" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.01" units_comment="metres (m)" />
            <h value="0.017320508076" units_comment="metres (m)" />
            <b value="0" units_comment="Pascal (Pa)" />
            <massbound value="0.001" units_comment="kg" />
            <massfluid value="0.001" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <begin mov="3" start="0.1" />
                <mvrect id="1" duration="1.5" next="2">
                    <vel x="1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="2" duration="1.5" next="1">
                    <vel x="-1" y="0" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="3" duration="1.1" next="4">
                    <vel x="0" y="1" z="0" units_comment="m/s" />
                </mvrect>
                <mvrect id="4" duration="1.1" next="3">
                    <vel x="0" y="-1" z="0" units_comment="m/s" />
                </mvrect>
                <objreal ref="1">
                    <begin mov="1" start="0.2" />
                    <mvrect id="1" duration="0.45" next="2">
                        <vel x="1" y="0" z="0" units_comment="m/s" />
                    </mvrect>
                    <mvrect id="2" duration="0.45" next="3">
                        <vel x="0" y="1" z="0" units_comment="m/s" />
                    </mvrect>
                    <mvrect id="3" duration="0.45" next="4">
                        <vel x="-1" y="0" z="0" units_comment="m/s" />
                    </mvrect>
                    <mvrect id="4" duration="0.45" next="1">
                        <vel x="0" y="-1" z="0" units_comment="m/s" />
                    </mvrect>
                </objreal>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="Motion03__Actual.vtk" mk="10-12" mkbound="0-2" />
        </vtkout>
    </execution>
</case>
