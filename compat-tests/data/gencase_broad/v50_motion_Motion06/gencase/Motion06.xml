<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:01">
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
                <pointmin x="-2" y="-1" z="0" />
                <pointmax x="2" y="1" z="2.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="face" />
                    <setmkbound mk="0" />
                    <drawprism rem="Base">
                        <point x="-0.3" y="-0.3" z="0" />
                        <point x="0.3" y="-0.3" z="0" />
                        <point x="0.3" y="0.3" z="0" />
                        <point x="-0.3" y="0.3" z="0" />
                        <point x="-0.2" y="-0.2" z="2" />
                        <point x="0.2" y="-0.2" z="2" />
                        <point x="0.2" y="0.2" z="2" />
                        <point x="-0.2" y="0.2" z="2" />
                    </drawprism>
                    <setmkbound mk="1" />
                    <drawbox rem="Axis">
                        <boxfill>all</boxfill>
                        <point x="-0.05" y="0" z="1.8" />
                        <size x="0.1" y="-0.7" z="0.1" />
                    </drawbox>
                    <setmkbound mk="3" />
                    <drawbox rem="Blade">
                        <boxfill>all</boxfill>
                        <point x="-1.4" y="-0.65" z="1.75" />
                        <size x="2.8" y="0.1" z="0.2" />
                    </drawbox>
                    <setmkbound mk="4" />
                    <drawbox rem="BlockRot">
                        <boxfill>all</boxfill>
                        <point x="-1.7" y="-0.7" z="1.45" />
                        <size x="0.8" y="0.05" z="0.8" />
                    </drawbox>
                    <setmkbound mk="5" />
                    <drawbox rem="BlockCir">
                        <boxfill>all</boxfill>
                        <point x="0.9" y="-0.7" z="1.45" />
                        <size x="0.8" y="0.05" z="0.8" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <obj>
                <objreal ref="1" />
                <objreal ref="3" />
                <objreal ref="4" />
                <begin mov="1" start="0" />
                <mvrotace id="1" duration="1000" anglesunits="degrees">
                    <ace ang="9" units_comment="degrees/s^2" />
                    <velini ang="-50" units_comment="degrees/s" />
                    <axisp1 x="0" y="0" z="1.85" />
                    <axisp2 x="0" y="1" z="1.85" />
                </mvrotace>
            </obj>
            <objreal ref="5">
                <begin mov="1" start="0" />
                <mvcirace id="1" duration="1000" anglesunits="degrees">
                    <ace ang="9" units_comment="degrees/s^2" />
                    <velini ang="-50" units_comment="degrees/s" />
                    <ref x="1.3" y="-0.7" z="1.85" />
                    <axisp1 x="0" y="0" z="1.85" />
                    <axisp2 x="0" y="1" z="1.85" />
                </mvcirace>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="35" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="101933" nb="101933" nbf="55147" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-1.7" y="-0.7" z="0" />
                    <posmax x="1.7" y="0.3" z="2.25" />
                </positions>
                <fixed count="55147" id="0-55146" mkcount="1" mkvalues="10" />
                <moving count="46786" id="55147-101932" mkcount="4" mkvalues="11,13-15" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="55147" />
            <moving mkbound="1" mk="11" begin="55147" count="2922" refmotion="0" />
            <moving mkbound="3" mk="13" begin="58069" count="15060" refmotion="1" />
            <moving mkbound="4" mk="14" begin="73129" count="14402" refmotion="2" />
            <moving mkbound="5" mk="15" begin="87531" count="14402" refmotion="3" />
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
            <obj>
                <begin mov="1" start="0" />
                <mvrotace id="1" duration="1000" anglesunits="degrees">
                    <ace ang="9" units_comment="degrees/s^2" />
                    <velini ang="-50" units_comment="degrees/s" />
                    <axisp1 x="0" y="0" z="1.85" />
                    <axisp2 x="0" y="1" z="1.85" />
                </mvrotace>
                <objreal ref="0" />
                <objreal ref="1" />
                <objreal ref="2" />
            </obj>
            <objreal ref="3">
                <begin mov="1" start="0" />
                <mvcirace id="1" duration="1000" anglesunits="degrees">
                    <ace ang="9" units_comment="degrees/s^2" />
                    <velini ang="-50" units_comment="degrees/s" />
                    <ref x="1.3" y="-0.7" z="1.85" />
                    <axisp1 x="0" y="0" z="1.85" />
                    <axisp2 x="0" y="1" z="1.85" />
                </mvcirace>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="Motion06__Actual.vtk" mk="10-11,13-15" mkbound="0-1,3-5" />
        </vtkout>
    </execution>
</case>
